// SHA-256 (src/io/sha256.h) against the test vectors of FIPS 180-2 (Appendix B), the digest of the
// empty message, every split of a message into two updates, and the sha256sum program.
#include "io/sha256.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "support/scenario_test_support.h"

namespace stratosat {
namespace {

TEST(Sha256Test, Fips180_2OneBlockMessage) {
  // FIPS 180-2, B.1: "abc"
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256Test, Fips180_2MultiBlockMessage) {
  // FIPS 180-2, B.2: 448 bits, so the padding needs a second block
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256Test, Fips180_2LongMessage) {
  // FIPS 180-2, B.3: one million 'a', fed in pieces of 1000 as a file is
  Sha256 h;
  const std::string piece(1000, 'a');
  for (int i = 0; i < 1000; ++i) h.Update(piece);
  EXPECT_EQ(h.HexDigest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256Test, EmptyMessage) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256().HexDigest(), Sha256Hex(""));
}

TEST(Sha256Test, EverySplitGivesTheSameDigest) {
  // 200 bytes cross the block boundaries 64, 128, 192 and the padding limit 56 mod 64
  std::string msg;
  for (int i = 0; i < 200; ++i) msg += static_cast<char>('!' + (i * 7) % 90);
  const std::string whole = Sha256Hex(msg);
  for (size_t cut = 0; cut <= msg.size(); ++cut) {
    Sha256 h;
    h.Update(msg.substr(0, cut));
    h.Update(msg.substr(cut));
    ASSERT_EQ(h.HexDigest(), whole) << "split at " << cut;
  }
}

TEST(Sha256Test, DigestDoesNotEndTheMessage) {
  // HexDigest pads a copy: the object goes on taking data
  Sha256 h;
  h.Update("ab");
  EXPECT_EQ(h.HexDigest(), Sha256Hex("ab"));
  h.Update("c");
  EXPECT_EQ(h.HexDigest(), Sha256Hex("abc"));
}

TEST(Sha256Test, AgreesWithSha256sum) {
  // an independent implementation: coreutils' sha256sum on 100000 bytes of every value
  FILE* probe = popen("command -v sha256sum", "r");
  char buf[256] = {};
  const bool have = probe && std::fgets(buf, sizeof buf, probe) != nullptr;
  if (probe) pclose(probe);
  if (!have) GTEST_SKIP() << "sha256sum not installed";
  const auto dir = TempDir("sha256");
  const std::string file = (dir / "data.bin").string();
  std::string data;
  for (int i = 0; i < 100000; ++i) data += static_cast<char>((i * 131 + i / 256) & 0xff);
  std::ofstream(file, std::ios::binary) << data;
  FILE* p = popen(("sha256sum '" + file + "'").c_str(), "r");
  ASSERT_NE(p, nullptr);
  char out[128] = {};
  ASSERT_NE(std::fgets(out, sizeof out, p), nullptr);
  pclose(p);
  EXPECT_EQ(std::string(out).substr(0, 64), Sha256Hex(data));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
