// SHA-256 (FIPS 180-4, the algorithm of FIPS 180-2), for the checksum of timeseries.csv that
// summary.json records: `sha256sum timeseries.csv` prints the same digest.
#ifndef STRATOSAT_IO_SHA256_H_
#define STRATOSAT_IO_SHA256_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace stratosat {

class Sha256 {
 public:
  Sha256();
  // appends bytes to the message
  void Update(const void* data, size_t size);
  void Update(std::string_view text) { Update(text.data(), text.size()); }
  // the digest of the message so far as 64 lowercase hex digits (the object is not changed)
  std::string HexDigest() const;

 private:
  void Block(const unsigned char* block);  // one 64-byte block into h_

  uint32_t h_[8];
  unsigned char buf_[64];
  size_t buf_len_ = 0;
  uint64_t total_ = 0;  // message length [bytes]
};

// the digest of text as 64 lowercase hex digits
std::string Sha256Hex(std::string_view text);

}  // namespace stratosat

#endif  // STRATOSAT_IO_SHA256_H_
