// The files a user MJCF names, checked before MuJoCo's compiler opens them
// (src/mujoco/mjcf_references.cc): a FIFO or a device named anywhere (an include, a mesh, a
// texture face, under meshdir) is refused by name instead of blocking the compiler forever; what
// MuJoCo reports itself (a missing file) is left to it, and a model with ordinary includes loads.
#include "mujoco/mjcf_references.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "io/input_error.h"
#include "mujoco/engine_model.h"
#include "mujoco/mjcf_load.h"
#include "support/text_mutation.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

const std::string kCommitted = std::string(STRATOSAT_MODELS_DIR) + "/stratosat.xml";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// a fresh folder, removed with the object
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() /
            ("stratosat_mjcf_refs_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(MjcfReferencesTest, FindsFileAttributesOutsideComments) {
  const MjcfReferences r = FindMjcfReferences(
      "<mujoco><!-- <include file=\"commented.xml\"/> -->\n"
      "<compiler meshdir='meshes' texturedir=\"tex\"/>"
      "<asset><mesh name=\"m\" file=\"a&amp;b.stl\"/>"
      "<texture type=\"cube\" fileright=\"r.png\" fileleft = 'l.png'/></asset>"
      "<![CDATA[ <include file=\"cdata.xml\"/> ]]><include file=\"inc.xml\"/></mujoco>");
  ASSERT_EQ(r.files.size(), 4u);
  EXPECT_EQ(r.files[0].element, "mesh");
  EXPECT_EQ(r.files[0].value, "a&b.stl");
  EXPECT_EQ(r.files[1].attribute, "fileright");
  EXPECT_EQ(r.files[2].value, "l.png");
  EXPECT_EQ(r.files[3].element, "include");
  EXPECT_EQ(r.dirs, (std::vector<std::string>{"meshes", "tex"}));
  // broken text: no endless loop, nothing invented
  EXPECT_TRUE(FindMjcfReferences("<mesh file=\"unterminated").files.empty());
  EXPECT_TRUE(FindMjcfReferences("<<<>>>< file = x").files.empty());
  EXPECT_TRUE(FindMjcfReferences("").files.empty());
}

TEST(MjcfReferencesTest, FifosAndDevicesAreRefusedByName) {
  const std::string good = ReadFile(kCommitted);
  const std::string size = "<size nuserdata=\"1\"/>";
  struct Case {
    const char* name;
    std::string xml;
    const char* special;  // the special file, relative to the folder ("" for /dev/zero)
    const char* element;  // as the message names it
  };
  const Case cases[] = {
      {"include", ReplaceOnce(good, size, size + "<include file=\"inc.xml\"/>"), "inc.xml",
       "<include file=\"inc.xml\">"},
      {"mesh", ReplaceOnce(good, "<asset>", "<asset><mesh name=\"mm\" file=\"m.stl\"/>"), "m.stl",
       "<mesh file=\"m.stl\">"},
      {"texture face",
       ReplaceOnce(good, "<asset>",
                   "<asset><texture name=\"tt\" type=\"cube\" fileright=\"t.png\" "
                   "fileleft=\"t.png\" fileup=\"t.png\" filedown=\"t.png\" filefront=\"t.png\" "
                   "fileback=\"t.png\"/>"),
       "t.png", "<texture fileright=\"t.png\">"},
      {"mesh under meshdir",
       ReplaceOnce(ReplaceOnce(good, "<asset>", "<asset><mesh name=\"mm\" file=\"m.stl\"/>"),
                   "autolimits=\"true\"", "autolimits=\"true\" meshdir=\"md\""),
       "md/m.stl", "<mesh file=\"m.stl\">"},
      {"hfield", ReplaceOnce(good, "<asset>", "<asset><hfield name=\"h\" file=\"h.png\"/>"),
       "h.png", "<hfield file=\"h.png\">"},
      {"a device by absolute path",
       ReplaceOnce(good, "<asset>", "<asset><texture name=\"tt\" type=\"2d\" file=\"/dev/zero\"/>"),
       "", "<texture file=\"/dev/zero\">"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_NE(c.xml, good);
    const TempDir dir;
    fs::create_directories(dir.path() / "md");
    if (*c.special) {
      ASSERT_EQ(mkfifo((dir.path() / c.special).c_str(), 0644), 0);
    }
    const fs::path model = dir.path() / "model.xml";
    Write(model, c.xml);
    try {
      CheckMjcfReferences(model.string());
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      std::cout << "[" << c.name << "] " << msg << "\n";
      EXPECT_EQ(msg.rfind(model.string() + ": " + c.element + ": names ", 0), 0u) << msg;
      EXPECT_NE(msg.find(*c.special ? "a FIFO (named pipe)" : "a character device"),
                std::string::npos)
          << msg;
    }
    // and LoadMjcfFile, the compiler's entry, returns with the same error instead of blocking
    EXPECT_THROW(LoadMjcfFile(model.string()), InputError);
  }
}

TEST(MjcfReferencesTest, AFifoInsideAnIncludedFileIsFound) {
  const TempDir dir;
  const std::string size = "<size nuserdata=\"1\"/>";
  Write(dir.path() / "model.xml",
        ReplaceOnce(ReadFile(kCommitted), size, size + "<include file=\"inner.xml\"/>"));
  Write(dir.path() / "inner.xml",
        "<mujoco><asset><mesh name=\"mm\" file=\"deep.stl\"/></asset></mujoco>");
  ASSERT_EQ(mkfifo((dir.path() / "deep.stl").c_str(), 0644), 0);
  try {
    CheckMjcfReferences((dir.path() / "model.xml").string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir.path() / "inner.xml").string() + ": <mesh", 0), 0u)
        << e.what();
  }
}

TEST(MjcfReferencesTest, OrdinaryFilesAreLeftToMuJoCo) {
  const TempDir dir;
  const std::string size = "<size nuserdata=\"1\"/>";
  // a regular include loads; a commented-out FIFO is no reference; a missing file is MuJoCo's
  Write(dir.path() / "model.xml",
        ReplaceOnce(ReadFile(kCommitted), size,
                    size + "<include file=\"inner.xml\"/><!-- <mesh file=\"fifo\"/> -->"));
  Write(dir.path() / "inner.xml",
        "<mujoco><custom><numeric name=\"n\" data=\"1\"/></custom></mujoco>");
  ASSERT_EQ(mkfifo((dir.path() / "fifo").c_str(), 0644), 0);
  EXPECT_NO_THROW(CheckMjcfReferences((dir.path() / "model.xml").string()));
  const ModelPtr m = LoadMjcfFile((dir.path() / "model.xml").string());
  EXPECT_NO_THROW(ResolveModel(m.get(), "model.xml"));
  Write(dir.path() / "missing.xml",
        ReplaceOnce(ReadFile(kCommitted), size, size + "<include file=\"nowhere.xml\"/>"));
  EXPECT_NO_THROW(CheckMjcfReferences((dir.path() / "missing.xml").string()));
  try {
    LoadMjcfFile((dir.path() / "missing.xml").string());
    ADD_FAILURE() << "a missing include loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo could not load the model"), std::string::npos)
        << e.what();
  }
  // the model file itself: a FIFO is refused before anything opens it
  try {
    CheckMjcfReferences((dir.path() / "fifo").string());
    ADD_FAILURE() << "a FIFO as the model";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a FIFO (named pipe), not an MJCF file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stratosat
