#include "mujoco/mjcf_references.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.h"

namespace stratosat {

namespace {

namespace fs = std::filesystem;

// deepest chain of includes followed (MuJoCo refuses a file included twice, so a chain ends)
constexpr int kMaxIncludeDepth = 20;

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' ||
         c == '.';
}

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// XML's predefined entities (&amp; last, so "&amp;lt;" stays "&lt;")
std::string Unescape(std::string v) {
  const char* from[5] = {"&lt;", "&gt;", "&quot;", "&apos;", "&amp;"};
  const char* to[5] = {"<", ">", "\"", "'", "&"};
  for (int k = 0; k < 5; ++k) {
    const std::string f = from[k];
    for (size_t p = v.find(f); p != std::string::npos; p = v.find(f, p + 1))
      v.replace(p, f.size(), to[k]);
  }
  return v;
}

// the position after the end marker `end` searched from `from`, or npos
size_t Skip(const std::string& x, size_t from, const char* end) {
  const size_t e = x.find(end, from);
  return e == std::string::npos ? e : e + std::char_traits<char>::length(end);
}

std::string KindOf(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void CheckText(const std::string& file, const std::string& model_dir,
               std::vector<std::string>& dirs, int depth, std::set<std::string>& seen) {
  const MjcfReferences refs = FindMjcfReferences(ReadAll(file));
  dirs.insert(dirs.end(), refs.dirs.begin(), refs.dirs.end());
  const std::string own_dir = fs::path(file).parent_path().string();
  for (const MjcfReference& r : refs.files) {
    if (r.value.empty() || r.value.find('\0') != std::string::npos) continue;  // MuJoCo's to report
    std::vector<fs::path> candidates;
    const fs::path v(r.value);
    if (v.is_absolute()) {
      candidates.push_back(v);
    } else {
      for (const std::string& base : {model_dir, own_dir}) {
        candidates.push_back(fs::path(base) / v);
        for (const std::string& d : dirs) candidates.push_back(fs::path(base) / d / v);
      }
    }
    for (const fs::path& c : candidates) {
      std::error_code ec;
      const fs::file_status st = fs::status(c, ec);
      if (!fs::exists(st) || fs::is_directory(st)) continue;  // MuJoCo reports these itself
      if (fs::is_regular_file(st)) {
        if (r.element == "include" && depth < kMaxIncludeDepth &&
            seen.insert(fs::weakly_canonical(c, ec).string()).second) {
          CheckText(c.string(), model_dir, dirs, depth + 1, seen);
        }
        continue;
      }
      throw InputError(file, "<" + r.element + " " + r.attribute + "=\"" + r.value + "\">",
                       "names " + c.lexically_normal().string() + ", " + KindOf(st) +
                           ": MuJoCo's compiler would wait on it or read it without end",
                       "regular files");
    }
  }
}

}  // namespace

MjcfReferences FindMjcfReferences(const std::string& x) {
  MjcfReferences out;
  const size_t n = x.size();
  size_t i = 0;
  while ((i = x.find('<', i)) != std::string::npos) {
    if (x.compare(i, 4, "<!--") == 0) {
      i = Skip(x, i + 4, "-->");
    } else if (x.compare(i, 9, "<![CDATA[") == 0) {
      i = Skip(x, i + 9, "]]>");
    } else if (x.compare(i, 2, "<?") == 0) {
      i = Skip(x, i + 2, "?>");
    } else if (x.compare(i, 2, "<!") == 0 || x.compare(i, 2, "</") == 0) {
      i = Skip(x, i + 2, ">");
    } else {
      size_t j = i + 1;
      while (j < n && IsNameChar(x[j])) ++j;
      const std::string element = x.substr(i + 1, j - i - 1);
      // attributes name="value" or name='value' up to the end of the tag
      while (j < n && x[j] != '>') {
        const size_t a = j;
        while (j < n && IsNameChar(x[j])) ++j;
        if (j == a) {
          ++j;  // a space, '/' or a stray character
          continue;
        }
        const std::string name = x.substr(a, j - a);
        while (j < n && IsSpace(x[j])) ++j;
        if (j >= n || x[j] != '=') continue;
        ++j;
        while (j < n && IsSpace(x[j])) ++j;
        if (j >= n || (x[j] != '"' && x[j] != '\'')) continue;
        const size_t e = x.find(x[j], j + 1);
        if (e == std::string::npos) return out;  // an unterminated value: MuJoCo's to report
        const std::string value = Unescape(x.substr(j + 1, e - j - 1));
        j = e + 1;
        if (name.compare(0, 4, "file") == 0) {
          out.files.push_back({element, name, value});
        } else if (name == "meshdir" || name == "texturedir" || name == "assetdir") {
          out.dirs.push_back(value);
        }
      }
      i = j;
    }
    if (i == std::string::npos || i >= n) break;
  }
  return out;
}

void CheckMjcfReferences(const std::string& mjcf_path) {
  std::error_code ec;
  const fs::file_status st = fs::status(mjcf_path, ec);
  if (!fs::exists(st)) return;  // MuJoCo reports a missing file
  if (fs::is_directory(st)) throw InputError(mjcf_path, "", "is a folder, not a file");
  if (!fs::is_regular_file(st)) {
    throw InputError(mjcf_path, "", "is " + KindOf(st) + ", not an MJCF file", "a regular file");
  }
  std::vector<std::string> dirs;
  std::set<std::string> seen = {fs::weakly_canonical(mjcf_path, ec).string()};
  CheckText(mjcf_path, fs::path(mjcf_path).parent_path().string(), dirs, 0, seen);
}

}  // namespace stratosat
