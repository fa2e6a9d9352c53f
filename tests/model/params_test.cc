// Tests of the parameter file loader (src/params.cc).
//
// The committed models/params.toml must load and hold Table 1 of the paper; every kind of bad input
// must be rejected with an InputError that tells the user which file, which key, and (where a range
// applies) what is accepted. Bad inputs are made by mutating the committed file's text, so each
// case differs from a known-good file in exactly one place.
#include "model/params.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "support/test_params.h"
#include "support/text_mutation.h"

namespace stratosat {
namespace {

const std::string kParamsPath = PaperParamsPath();

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// 1-based line number of the first occurrence of `needle`
int LineOf(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

// a fresh, unique temporary folder (removed by the caller)
std::filesystem::path MakeTempDir(const std::string& tag) {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("stratosat_params_test_" + tag + "_" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  return dir;
}

// ---------------------------------------------------------------------------------------------
// the committed file

TEST(ParamsTest, CommittedFileHoldsTable1) {
  const Params p = LoadParams(kParamsPath);
  // exact equality: the file and this test write the same decimal literals, and both go through
  // correctly rounded decimal-to-double conversion, so they give the same double
  EXPECT_EQ(p.m_B, 4430.0);
  EXPECT_EQ(p.m_T, 22.5);
  EXPECT_EQ(p.m_S, 90.0);
  EXPECT_EQ(p.m_added, 2215.0);
  EXPECT_EQ(p.g_B, 9.694);
  EXPECT_EQ(p.g_T, 9.718);
  EXPECT_EQ(p.g_S, 9.740);
  EXPECT_EQ(p.rho_B, 0.00846);
  EXPECT_EQ(p.rho_S, 0.00846);
  EXPECT_EQ(p.S_B, 6496.3);
  EXPECT_EQ(p.S_S, 6.05);
  EXPECT_EQ(p.l, 15000.0);
  EXPECT_EQ(p.J_z, 226.9);
  EXPECT_EQ(p.x_OA, -0.686);
  EXPECT_EQ(p.x_OR, -3.43);
  EXPECT_EQ(p.C_Bx, 0.5);
  // 2 pi: the file holds the 17-digit text of the double nearest 2 pi, which reads back exactly
  EXPECT_EQ(p.C_SC, 2.0 * M_PI);
  EXPECT_EQ(p.C_RC, 2.0 * M_PI);
  EXPECT_EQ(p.V35, 30.0);
  EXPECT_EQ(p.V20, 5.0);
  // our assumptions (PAPER_ERRATA.md): S_R = 2 m^2, offsets zero
  EXPECT_EQ(p.S_R, 2.0);
  EXPECT_EQ(p.z_OA, 0.0);
  EXPECT_EQ(p.z_OC, 0.0);
  EXPECT_EQ(p.z_OR, 0.0);
}

TEST(ParamsTest, BuoyancyIsExactBalance) {
  const Params p = LoadParams(kParamsPath);
  const double hand = 4430.0 * 9.694 + 22.5 * 9.718 + 90.0 * 9.740;  // 44039.675 N
  std::cout.precision(17);
  std::cout << "B = " << p.B << " N (hand 44039.675, B - 44039.675 = " << p.B - 44039.675
            << " N)\n";
  std::ostringstream diff;
  diff << std::scientific << p.B - 44039.675;
  RecordProperty("B_minus_44039_675_N", diff.str());
  EXPECT_TRUE(p.B_is_balance);
  // three products and two sums of numbers ~4.4e4: each rounding is <= half an ulp of 4.4e4
  // (3.6e-12 N), plus the decimal inputs' own representation error (~1e-16 relative): ~1e-11 N.
  // 1e-9 N leaves a factor 100 and is still 3e8 times smaller than Table 1's 0.325 N rounding
  EXPECT_NEAR(p.B, 44039.675, 1e-9);
  // the loader fills B with Weight() itself: exactly the same operations, so exactly the
  // same double
  EXPECT_EQ(p.B, p.Weight());
  EXPECT_NEAR(p.B, hand, 1e-9);  // same bound as above
}

TEST(ParamsTest, NumericBuoyancyOverridesBalance) {
  const std::string good = ReadFile(kParamsPath);
  const Params p = ParseParams(ReplaceOnce(good, "B = \"balance\"", "B = 44040.0"), "test.toml");
  EXPECT_EQ(p.B, 44040.0);
  EXPECT_FALSE(p.B_is_balance);
  // an integer is a number too
  const Params q = ParseParams(ReplaceOnce(good, "B = \"balance\"", "B = 44040"), "test.toml");
  EXPECT_EQ(q.B, 44040.0);
  EXPECT_FALSE(q.B_is_balance);
}

TEST(ParamsTest, IntegerValuesAreAccepted) {
  const std::string good = ReadFile(kParamsPath);
  const Params p = ParseParams(ReplaceOnce(good, "m_B = 4430.0", "m_B = 4430"), "test.toml");
  EXPECT_EQ(p.m_B, 4430.0);
}

TEST(ParamsTest, ParseOfCommittedTextEqualsLoad) {
  const Params a = LoadParams(kParamsPath);
  const Params b = ParseParams(ReadFile(kParamsPath), "test.toml");
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(a.l, b.l);
  EXPECT_EQ(a.delta_max, b.delta_max);
}

// ---------------------------------------------------------------------------------------------
// bad inputs, one mutation of the good file each

struct BadCase {
  const char* name;
  const char* from;  // text of the good file to replace
  const char* to;
  std::string key;  // what the message must name (section.key, or "line N" for syntax errors)
  bool accepted;    // the message must say what is accepted
};

std::string SafeName(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

TEST(ParamsTest, BadInputsAreRejectedWithUsefulMessages) {
  const std::string good = ReadFile(kParamsPath);
  const std::string syntax_line = "line " + std::to_string(LineOf(good, "m_T = 22.5"));
  const std::vector<BadCase> cases = {
      {"TOML syntax error", "m_T = 22.5", "m_T = = 22.5", syntax_line, false},
      {"unknown key (typo m_b)", "m_B = 4430.0", "m_b = 4430.0", "balloon.m_b", true},
      {"unknown section", "[wind]", "[winds]", "winds", true},
      {"missing key", "g_T = 9.718", "# g_T removed", "tether.g_T", true},
      {"string instead of number", "l = 15000.0", "l = \"15000\"", "tether.l", true},
      {"boolean", "C_Bx = 0.5", "C_Bx = true", "balloon.C_Bx", true},
      {"array", "S_B = 6496.3", "S_B = [6496.3]", "balloon.S_B", true},
      {"NaN", "rho_B = 0.00846", "rho_B = nan", "balloon.rho_B", true},
      {"inf", "V35 = 30.0", "V35 = inf", "wind.V35", true},
      {"negative mass", "m_S = 90.0", "m_S = -90.0", "sail.m_S", true},
      {"zero mass", "m_T = 22.5", "m_T = 0.0", "tether.m_T", true},
      {"zero length", "l = 15000.0", "l = 0.0", "tether.l", true},
      {"tether length out of range (km typed as m)", "l = 15000.0", "l = 1e6", "tether.l", true},
      {"negative area", "S_S = 6.05", "S_S = -6.05", "sail.S_S", true},
      {"B bad string", "B = \"balance\"", "B = \"balanced\"", "balloon.B", true},
      {"B negative", "B = \"balance\"", "B = -44040.0", "balloon.B", true},
      {"B zero", "B = \"balance\"", "B = 0", "balloon.B", true},
      {"delta_max > pi/2", "delta_max = 0.5235987755982988", "delta_max = 1.6", "rudder.delta_max",
       true},
      {"rho negative", "rho_S = 0.00846", "rho_S = -0.1", "sail.rho_S", true},
      {"gravity unit mistake (cm/s^2)", "g_B = 9.694", "g_B = 969.4", "balloon.g_B", true},
  };
  ASSERT_GE(cases.size(), 15u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string text = ReplaceOnce(good, c.from, c.to);
    ASSERT_NE(text, good);
    try {
      ParseParams(text, "test.toml");
      ADD_FAILURE() << c.name << ": no InputError thrown";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      std::cout << "[" << c.name << "] " << msg << "\n";
      RecordProperty(SafeName(c.name), msg);
      EXPECT_NE(msg.find("test.toml"), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.key), std::string::npos) << "expected key " << c.key << " in: " << msg;
      if (c.accepted) {
        EXPECT_NE(msg.find("accepted"), std::string::npos) << msg;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.name << ": threw a non-InputError: " << e.what();
    }
  }
}

// Where the loader accepts 0 (ISSUE8 section 2): only where 0 is valid physics in open loop (no
// drag, no sail or rudder force, no arm, no wind, no wind shear). What the hierarchical controller
// needs on top of that is checked with the scenario, which knows whether it runs in closed loop
// (control/controller_preconditions.h; tests/io/scenario_test.cc).
TEST(ParamsTest, ZeroOnlyWhereOpenLoopPhysicsHasIt) {
  const std::string good = ReadFile(kParamsPath);
  const char* rejected[][2] = {
      {"m_B = 4430.0", "balloon.m_B"}, {"g_B = 9.694", "balloon.g_B"},
      {"S_B = 6496.3", "balloon.S_B"}, {"m_T = 22.5", "tether.m_T"},
      {"g_T = 9.718", "tether.g_T"},   {"m_S = 90.0", "sail.m_S"},
      {"g_S = 9.740", "sail.g_S"},     {"J_z = 226.9", "sail.J_z"},
      {"S_S = 6.05", "sail.S_S"},      {"delta_max = 0.5235987755982988", "rudder.delta_max"},
  };
  for (const auto& r : rejected) {
    const std::string from = r[0];
    const std::string to = from.substr(0, from.find('=')) + "= 0.0";
    try {
      ParseParams(ReplaceOnce(good, from, to), "test.toml");
      ADD_FAILURE() << to << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(r[1]), std::string::npos) << e.what();
    }
  }
  const char* accepted[] = {"m_added = 2215.0",
                            "rho_B = 0.00846",
                            "C_Bx = 0.5",
                            "rho_S = 0.00846",
                            "C_SC = 6.283185307179586",
                            "S_R = 2.0",
                            "C_RC = 6.283185307179586",
                            "x_OA = -0.686",
                            "x_OR = -3.43",
                            "V35 = 30.0",
                            "V20 = 5.0"};
  for (const char* from : accepted) {
    const std::string f = from;
    const std::string to = f.substr(0, f.find('=')) + "= 0.0";
    EXPECT_NO_THROW(ParseParams(ReplaceOnce(good, f, to), "test.toml")) << to;
  }
  // no wind shear: V20 = V35
  const Params p = ParseParams(ReplaceOnce(good, "V20 = 5.0", "V20 = 30.0"), "test.toml");
  EXPECT_EQ(p.V20, p.V35);
}

// Masses and the sail's yaw inertia have positive lower bounds where MuJoCo's compiler needs them
// (params.cc: 1e-6 kg, 1e-9 kg m^2): below, the message names the parameter and its range, not
// "generated MJCF: MuJoCo could not load the model" (tests/mujoco/mjcf_builder_test.cc compiles
// the bounds themselves)
TEST(ParamsTest, TinyMassesAndYawInertiaNameTheirRange) {
  const std::string good = ReadFile(kParamsPath);
  const char* cases[][3] = {{"m_B = 4430.0", "m_B = 1e-300", "balloon.m_B"},
                            {"m_T = 22.5", "m_T = 5e-7", "tether.m_T"},
                            {"m_S = 90.0", "m_S = 1e-9", "sail.m_S"},
                            {"J_z = 226.9", "J_z = 1e-300", "sail.J_z"}};
  for (const auto& c : cases) {
    try {
      ParseParams(ReplaceOnce(good, c[0], c[1]), "test.toml");
      ADD_FAILURE() << c[1] << " accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(std::string("test.toml: ") + c[2] + " (line ", 0), 0u) << msg;
      EXPECT_NE(msg.find(": out of range: "), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string(c[2]).find("J_z") != std::string::npos ? "1e-09 <= J_z"
                                                                            : "1e-06 <= m_"),
                std::string::npos)
          << msg;
    }
  }
  const Params p = ParseParams(
      ReplaceOnce(ReplaceOnce(good, "m_S = 90.0", "m_S = 1e-6"), "J_z = 226.9", "J_z = 1e-9"),
      "test.toml");
  EXPECT_EQ(p.m_S, 1e-6);
  EXPECT_EQ(p.J_z, 1e-9);
}

TEST(ParamsTest, UnopenableFilesSayWhy) {
  const auto dir = MakeTempDir("why");
  std::filesystem::create_symlink(dir / "a", dir / "b");
  std::filesystem::create_symlink(dir / "b", dir / "a");
  try {
    LoadParams((dir / "a").string());
    ADD_FAILURE() << "a loop of links loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Too many levels of symbolic links"), std::string::npos)
        << e.what();
  }
  try {
    LoadParams("");
    ADD_FAILURE() << "an empty path loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("\"\": an empty file name", 0), 0u) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ParamsTest, SyntaxErrorNamesTheLine) {
  const std::string good = ReadFile(kParamsPath);
  const std::string text = ReplaceOnce(good, "S_S = 6.05", "S_S = 6.05.1");
  const int line = LineOf(text, "S_S = 6.05.1");
  try {
    ParseParams(text, "test.toml");
    FAIL() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::cout << msg << "\n";
    EXPECT_NE(msg.find("test.toml: line " + std::to_string(line)), std::string::npos) << msg;
    EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
  }
}

// ---------------------------------------------------------------------------------------------
// files

TEST(ParamsTest, MissingFileNamesThePath) {
  const auto dir = MakeTempDir("missing");
  const std::string path = (dir / "does_not_exist.toml").string();
  try {
    LoadParams(path);
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::cout << msg << "\n";
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
  }
  std::filesystem::remove_all(dir);
}

TEST(ParamsTest, DirectoryNamesThePath) {
  const auto dir = MakeTempDir("dir");
  const std::string path = dir.string();
  try {
    LoadParams(path);
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    std::cout << msg << "\n";
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    // the message must say what is wrong (a folder), not report keys missing from an empty text
    EXPECT_TRUE(msg.find("folder") != std::string::npos ||
                msg.find("directory") != std::string::npos)
        << msg;
    EXPECT_EQ(msg.find("missing required key"), std::string::npos) << msg;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
