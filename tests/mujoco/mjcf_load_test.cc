// Compiling MJCF (src/mujoco/mjcf_load.h) from a file or from text: a good model compiles to the
// same mjModel either way (the generated paper model too), and every refusal is an InputError (the
// CLI's exit code 2, a user error) naming the source: broken XML and a schema violation with
// MuJoCo's own message, a missing file, a folder, a device or a FIFO (refused before MuJoCo opens
// it: it would wait for a writer forever), and empty text (which MuJoCo's virtual file system
// cannot hold: mju_error, an internal error, if it were passed on).
#include "mujoco/mjcf_load.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/input_error.h"
#include "mujoco/mjcf_builder.h"
#include "support/scenario_test_support.h"
#include "support/test_params.h"

namespace stratosat {
namespace {

// a hinge pendulum: 2 bodies (world and one), 1 joint, 1 geom
const char* const kPendulum =
    "<mujoco model=\"pendulum\">\n"
    "  <worldbody>\n"
    "    <body name=\"bob\" pos=\"0 0 1\">\n"
    "      <joint name=\"swing\" type=\"hinge\" axis=\"0 1 0\"/>\n"
    "      <geom type=\"sphere\" size=\"0.1\" mass=\"2\"/>\n"
    "    </body>\n"
    "  </worldbody>\n"
    "</mujoco>\n";

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

class MjcfLoadTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = TempDir("mjcf_load_test"); }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(MjcfLoadTest, GoodModelFromTextAndFile) {
  const ModelPtr a = LoadMjcfText(kPendulum, "pendulum text");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->nbody, 2);
  EXPECT_EQ(a->njnt, 1);
  EXPECT_EQ(a->nq, 1);
  EXPECT_EQ(a->ngeom, 1);
  EXPECT_EQ(a->body_mass[1], 2.0);
  EXPECT_EQ(mj_name2id(a.get(), mjOBJ_JOINT, "swing"), 0);

  const ModelPtr b = LoadMjcfFile(Write("pendulum.xml", kPendulum));
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->nbody, a->nbody);
  EXPECT_EQ(b->nq, a->nq);
  EXPECT_EQ(b->body_mass[1], a->body_mass[1]);
  EXPECT_EQ(b->body_inertia[3 * 1 + 0], a->body_inertia[3 * 1 + 0]);

  // the model owns what it needs: data made from it steps
  DataPtr d(mj_makeData(b.get()));
  ASSERT_NE(d, nullptr);
  mj_step(b.get(), d.get());
  EXPECT_GT(d->time, 0.0);
}

TEST_F(MjcfLoadTest, GeneratedPaperModelCompilesAsTheCommittedFile) {
  // models/stratosat.xml is the generator's output: the two compile to the same sizes and masses
  const ModelPtr gen = LoadMjcfText(BuildMjcf(PaperParams()), "generated");
  const ModelPtr file = LoadMjcfFile(std::string(STRATOSAT_MODELS_DIR) + "/stratosat.xml");
  EXPECT_EQ(gen->nbody, file->nbody);
  EXPECT_EQ(gen->njnt, file->njnt);
  EXPECT_EQ(gen->nq, file->nq);
  EXPECT_EQ(gen->nu, file->nu);
  for (int i = 0; i < gen->nbody; ++i) EXPECT_EQ(gen->body_mass[i], file->body_mass[i]) << i;
}

TEST_F(MjcfLoadTest, BrokenXmlGivesMuJoCosMessage) {
  // an element left open: tinyxml2's error through MuJoCo, with the line
  const std::string path = Write("broken.xml", "<mujoco>\n<worldbody>\n</mujoco>\n");
  const std::string msg = ErrorOf([&] { LoadMjcfFile(path); });
  EXPECT_TRUE(StartsWith(msg, path + ": MuJoCo could not load the model: XML parse error")) << msg;
  EXPECT_NE(msg.find("XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos) << msg;
  // from text, the message names the caller's source
  const std::string t = ErrorOf([] { LoadMjcfText("<mujoco>\n<worldbody>\n", "my text"); });
  EXPECT_TRUE(StartsWith(t, "my text: MuJoCo could not load the model: XML parse error")) << t;
}

TEST_F(MjcfLoadTest, SchemaViolationGivesMuJoCosMessage) {
  const std::string msg = ErrorOf([] {
    LoadMjcfText("<mujoco>\n<worldbody>\n<gadget/>\n</worldbody>\n</mujoco>\n", "schema text");
  });
  EXPECT_TRUE(StartsWith(msg,
                         "schema text: MuJoCo could not load the model: XML Error: Schema "
                         "violation: unrecognized element"))
      << msg;
  EXPECT_NE(msg.find("'gadget', line 3"), std::string::npos) << msg;
}

TEST_F(MjcfLoadTest, CompilerErrorGivesMuJoCosMessage) {
  // valid XML and schema, refused by the compiler: a sphere of negative size
  const std::string msg = ErrorOf([] {
    LoadMjcfText(
        "<mujoco><worldbody><body><geom type=\"sphere\" size=\"-1\"/></body></worldbody>"
        "</mujoco>",
        "bad size");
  });
  EXPECT_TRUE(StartsWith(msg, "bad size: MuJoCo could not load the model: ")) << msg;
  EXPECT_GT(msg.size(), std::string("bad size: MuJoCo could not load the model: ").size()) << msg;
}

TEST_F(MjcfLoadTest, MissingFile) {
  const std::string path = Path("absent.xml");
  const std::string msg = ErrorOf([&] { LoadMjcfFile(path); });
  EXPECT_TRUE(StartsWith(msg, path + ": ")) << msg;
  EXPECT_NE(msg.find("FILE_NOT_FOUND"), std::string::npos) << msg;
}

TEST_F(MjcfLoadTest, FolderIsRefused) {
  EXPECT_EQ(ErrorOf([&] { LoadMjcfFile(dir_.string()); }),
            dir_.string() + ": is a folder, not a file");
}

TEST_F(MjcfLoadTest, DeviceIsRefused) {
  EXPECT_EQ(ErrorOf([] { LoadMjcfFile("/dev/null"); }),
            "/dev/null: is not a regular file (accepted: an MJCF (XML) file)");
}

TEST_F(MjcfLoadTest, FifoIsRefusedWithoutBeingOpened) {
  // as in toml_input_test: a writer offers a good model through the FIFO, so a loader that opened
  // it would compile it and return (the test fails instead of hanging); the test releases the
  // writer afterwards with a reader of its own, closed after the writer is done
  const std::string path = Path("pipe.xml");
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  std::thread writer([&] {
    const int fd = open(path.c_str(), O_WRONLY);
    if (fd < 0) return;
    const std::string text = kPendulum;
    (void)!write(fd, text.data(), text.size());
    close(fd);
  });
  std::string msg;
  try {
    LoadMjcfFile(path);
  } catch (const InputError& e) {
    msg = e.what();
  }
  const int reader = open(path.c_str(), O_RDONLY | O_NONBLOCK);
  writer.join();
  if (reader >= 0) close(reader);
  EXPECT_EQ(msg, path + ": is not a regular file (accepted: an MJCF (XML) file)");
}

TEST_F(MjcfLoadTest, EmptyTextAndEmptyFile) {
  EXPECT_EQ(ErrorOf([] { LoadMjcfText("", "empty text"); }),
            "empty text: MuJoCo could not load the model: the MJCF text is empty");
  const std::string path = Write("empty.xml", "");
  const std::string msg = ErrorOf([&] { LoadMjcfFile(path); });
  EXPECT_TRUE(StartsWith(msg, path + ": MuJoCo could not load the model: ")) << msg;
  EXPECT_NE(msg.find("XML_ERROR_EMPTY_DOCUMENT"), std::string::npos) << msg;
}

TEST_F(MjcfLoadTest, RefusalsAreUserErrors) {
  // InputError is what main.cc maps to exit code 2; nothing else (an internal error, exit 1)
  EXPECT_THROW(LoadMjcfText("not xml", "t"), InputError);
  EXPECT_THROW(LoadMjcfText("", "t"), InputError);
  EXPECT_THROW(LoadMjcfFile(Path("absent.xml")), InputError);
  EXPECT_THROW(LoadMjcfFile(dir_.string()), InputError);
}

}  // namespace
}  // namespace stratosat
