// Parameter file loader: TOML -> validated Params.
//
// The file has sections [balloon], [tether], [sail], [rudder], [wind]; every key listed in kSpecs is
// required, no other key is accepted, every value must be a finite number inside its range.
#include "params.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "input_error.h"

namespace stratosat {

namespace {

// one accepted key: where it lives, its unit, its accepted range and which field it fills
struct Spec {
  const char* section;
  const char* key;
  const char* unit;
  double lo;       // lower bound
  bool lo_open;    // true: value > lo, false: value >= lo
  double hi;       // upper bound (inclusive)
  double Params::*field;
};

// Ranges are physical plausibility bounds, wide enough for any stratospheric-satellite design study
// and tight enough to catch unit mistakes (a length in km, a mass in g) and sign errors.
const std::vector<Spec>& Specs() {
  static const std::vector<Spec> specs = {
      {"balloon", "m_B", "kg", 0, true, 1e6, &Params::m_B},
      {"balloon", "m_added", "kg", 0, false, 1e6, &Params::m_added},
      {"balloon", "g_B", "m/s^2", 0, true, 20, &Params::g_B},
      {"balloon", "rho_B", "kg/m^3", 0, false, 1.5, &Params::rho_B},
      {"balloon", "S_B", "m^2", 0, true, 1e6, &Params::S_B},
      {"balloon", "C_Bx", "-", 0, false, 10, &Params::C_Bx},
      // B is handled separately: a number in (0, 1e8] N or the string "balance"
      {"tether", "m_T", "kg", 0, true, 1e5, &Params::m_T},
      {"tether", "l", "m", 100, false, 50000, &Params::l},
      {"tether", "g_T", "m/s^2", 0, true, 20, &Params::g_T},
      {"sail", "m_S", "kg", 0, true, 1e5, &Params::m_S},
      {"sail", "g_S", "m/s^2", 0, true, 20, &Params::g_S},
      {"sail", "J_z", "kg m^2", 0, true, 1e7, &Params::J_z},
      {"sail", "rho_S", "kg/m^3", 0, false, 1.5, &Params::rho_S},
      {"sail", "S_S", "m^2", 0, true, 1e4, &Params::S_S},
      {"sail", "C_SC", "1/rad", 0, false, 20, &Params::C_SC},
      {"sail", "x_OA", "m", -100, false, 100, &Params::x_OA},
      {"sail", "z_OA", "m", -100, false, 100, &Params::z_OA},
      {"sail", "z_OC", "m", -100, false, 100, &Params::z_OC},
      {"rudder", "S_R", "m^2", 0, false, 1e4, &Params::S_R},
      {"rudder", "C_RC", "1/rad", 0, false, 20, &Params::C_RC},
      {"rudder", "x_OR", "m", -100, false, 100, &Params::x_OR},
      {"rudder", "z_OR", "m", -100, false, 100, &Params::z_OR},
      {"rudder", "delta_max", "rad", 0, true, 1.5707963267948966, &Params::delta_max},
      {"wind", "V35", "m/s", -200, false, 200, &Params::V35},
      {"wind", "V20", "m/s", -200, false, 200, &Params::V20},
  };
  return specs;
}

std::string Num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string Range(const Spec& s) {
  return Num(s.lo) + (s.lo_open ? " < " : " <= ") + s.key + " <= " + Num(s.hi) + " " + s.unit;
}

std::string TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "not a number";
  }
}

// line of a node in the file, as " (line N)" or empty when unknown
std::string Line(const toml::node& n) {
  const auto& src = n.source();
  if (src.begin.line == 0) return "";
  return " (line " + std::to_string(src.begin.line) + ")";
}

// reads a numeric value (TOML integer or float); throws on any other type or non-finite value
double ReadNumber(const toml::node& n, const std::string& file, const std::string& key,
                  const std::string& accepted) {
  double v;
  if (auto f = n.as_floating_point()) {
    v = f->get();
  } else if (auto i = n.as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    throw InputError(file, key + Line(n), "is " + TypeName(n) + ", expected a number", accepted);
  }
  if (std::isnan(v)) throw InputError(file, key + Line(n), "is NaN", accepted);
  if (std::isinf(v)) throw InputError(file, key + Line(n), "is infinite", accepted);
  return v;
}

}  // namespace

Params ParseParams(const std::string& toml_text, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name, "line " + std::to_string(e.source().begin.line),
                     "TOML syntax error: " + std::string(e.description()));
  }

  const std::set<std::string> sections = {"balloon", "tether", "sail", "rudder", "wind"};
  // reject unknown sections and keys first, so a typo is reported as a typo, not as a missing key
  for (const auto& [sec_key, sec_node] : root) {
    const std::string sec(sec_key.str());
    if (!sections.count(sec)) {
      throw InputError(name, sec + Line(sec_node), "unknown section",
                       "balloon, tether, sail, rudder, wind");
    }
    const toml::table* tbl = sec_node.as_table();
    if (!tbl) throw InputError(name, sec + Line(sec_node), "must be a table [" + sec + "]");
    for (const auto& [key, node] : *tbl) {
      const std::string k(key.str());
      bool known = (sec == "balloon" && k == "B");
      std::string list = (sec == "balloon") ? "B" : "";
      for (const Spec& s : Specs()) {
        if (sec != s.section) continue;
        if (k == s.key) known = true;
        list += (list.empty() ? "" : ", ") + std::string(s.key);
      }
      if (!known) throw InputError(name, sec + "." + k + Line(node), "unknown key", list);
    }
  }

  Params p;
  for (const Spec& s : Specs()) {
    const std::string full = std::string(s.section) + "." + s.key;
    const toml::node* n = root[s.section][s.key].node();
    if (!n) throw InputError(name, full, "missing required key", Range(s));
    const double v = ReadNumber(*n, name, full, Range(s));
    const bool lo_ok = s.lo_open ? v > s.lo : v >= s.lo;
    if (!lo_ok || v > s.hi) throw InputError(name, full + Line(*n), "out of range: " + Num(v), Range(s));
    p.*(s.field) = v;
  }

  // buoyancy: "balance" (Assumption 2, exact balance) or a number of newtons
  const std::string b_accepted = "\"balance\" or a number 0 < B <= 1e8 N";
  const toml::node* b = root["balloon"]["B"].node();
  if (!b) throw InputError(name, "balloon.B", "missing required key", b_accepted);
  if (auto str = b->as_string()) {
    if (str->get() != "balance") {
      throw InputError(name, "balloon.B" + Line(*b), "unknown value \"" + str->get() + "\"",
                       b_accepted);
    }
    p.B = p.Weight();
    p.B_is_balance = true;
  } else {
    const double v = ReadNumber(*b, name, "balloon.B", b_accepted);
    if (!(v > 0 && v <= 1e8)) {
      throw InputError(name, "balloon.B" + Line(*b), "out of range: " + Num(v), b_accepted);
    }
    p.B = v;
    p.B_is_balance = false;
  }
  return p;
}

Params LoadParams(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open parameter file (missing or unreadable)");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read parameter file");
  return ParseParams(buf.str(), path);
}

}  // namespace stratosat
