#include "io/path_component.h"

#include <cstdio>

namespace stratosat {

namespace {

std::string Hex(unsigned cp) {
  char hex[16];
  std::snprintf(hex, sizeof hex, cp <= 0xff ? "0x%02x" : "U+%04X", cp);
  return hex;
}

// the code point of the UTF-8 sequence at s[i] (advancing i), or -1 for an invalid sequence
// (truncated, overlong, a surrogate, above U+10FFFF)
long NextCodePoint(const std::string& s, size_t& i) {
  const unsigned char c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int more = 0;
  long cp = 0, min = 0;
  if ((c & 0xe0) == 0xc0) {
    more = 1, cp = c & 0x1f, min = 0x80;
  } else if ((c & 0xf0) == 0xe0) {
    more = 2, cp = c & 0x0f, min = 0x800;
  } else if ((c & 0xf8) == 0xf0) {
    more = 3, cp = c & 0x07, min = 0x10000;
  } else {
    return -1;
  }
  for (int k = 0; k < more; ++k) {
    if (i >= s.size()) return -1;
    const unsigned char d = static_cast<unsigned char>(s[i++]);
    if ((d & 0xc0) != 0x80) return -1;
    cp = (cp << 6) | (d & 0x3f);
  }
  if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return -1;
  return cp;
}

// characters a terminal or a listing shows other than they are: the C0 and C1 controls and DEL
// (they move the cursor, change colours, end lines), the line and paragraph separators, and the
// bidirectional controls (they reorder what follows: "a\u202Egnp.exe" shows as "aexe.png")
bool Invisible(long cp) {
  return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f) || cp == 0x2028 || cp == 0x2029 || cp == 0x200e ||
         cp == 0x200f || (cp >= 0x202a && cp <= 0x202e) || (cp >= 0x2066 && cp <= 0x2069) ||
         cp == 0xfeff;
}

}  // namespace

std::string PathComponentProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxPathComponent) {
    return "is " + std::to_string(name.size()) + " bytes long";
  }
  if (name == "." || name == "..") return "\"" + name + "\" is not a folder name";
  for (size_t i = 0; i < name.size();) {
    const long cp = NextCodePoint(name, i);
    if (cp < 0) return "is not valid UTF-8";
    if (cp == '/' || cp == '\\') return std::string("contains '") + static_cast<char>(cp) + "'";
    if (Invisible(cp)) {
      return std::string(cp < 0x80 || (cp >= 0x7f && cp <= 0x9f)
                             ? "contains the control character "
                             : "contains the invisible character ") +
             Hex(static_cast<unsigned>(cp));
    }
  }
  // a leading '.' hides the folder; a space at either end is invisible in listings and messages;
  // a leading '-' makes the folder's name an option to the commands it is given to (rm -rf), a
  // leading '~' a home folder to a shell
  if (name.front() == '.') return "starts with '.'";
  if (name.front() == ' ') return "starts with a space";
  if (name.back() == ' ') return "ends with a space";
  if (name.front() == '-') return "starts with '-'";
  if (name.front() == '~') return "starts with '~'";
  return "";
}

}  // namespace stratosat
