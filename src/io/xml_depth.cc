// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of xml_depth.h.
#include "xml_depth.h"

#include <pliant/io/file_error.h>

namespace pliant::io::internal {
namespace {

// Streams characters, counting lines.
class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}
  bool Next(char* c) {
    const int v = in_.get();
    if (v == std::char_traits<char>::eof()) return false;
    *c = static_cast<char>(v);
    if (*c == '\n') ++line_;
    return true;
  }
  int Peek() { return in_.peek(); }
  int line() const { return line_; }

 private:
  std::istream& in_;
  int line_ = 1;
};

// Skips to just after `end` (e.g. "-->"); false at end of input.
bool SkipPast(Reader* r, const std::string& end) {
  std::size_t matched = 0;
  char c;
  while (r->Next(&c)) {
    matched = c == end[matched] ? matched + 1 : (c == end[0] ? 1 : 0);
    if (matched == end.size()) return true;
  }
  return false;
}

}  // namespace

void CheckXmlDepth(std::istream& in, const std::string& path, int max_depth) {
  Reader r(in);
  int depth = 0;
  char c;
  while (r.Next(&c)) {
    if (c != '<') continue;
    char d;
    if (!r.Next(&d)) return;
    if (d == '?') {  // processing instruction / XML declaration
      if (!SkipPast(&r, "?>")) return;
    } else if (d == '!') {  // comment, CDATA or declaration
      char e;
      if (!r.Next(&e)) return;
      if (e == '-') {
        if (!SkipPast(&r, "-->")) return;
      } else if (e == '[') {
        if (!SkipPast(&r, "]]>")) return;
      } else if (!SkipPast(&r, ">")) {  // <!DOCTYPE …> (internal subsets are not nested elements)
        return;
      }
    } else if (d == '/') {  // end tag
      if (depth > 0) --depth;
      if (!SkipPast(&r, ">")) return;
    } else {  // start tag: skip attributes (quoted values may hold '>' or '/')
      char quote = 0, previous = d;
      bool closed = false;
      while (r.Next(&c)) {
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          closed = previous == '/';
          break;
        }
        previous = c;
      }
      if (!closed && ++depth > max_depth)
        throw FileError(path, "line " + std::to_string(r.line()) + ": XML elements nested deeper than " +
                                  std::to_string(max_depth) + " levels (pliant's limit, docs/limits.md; its XML "
                                  "parsers recurse per level)");
    }
  }
}

}  // namespace pliant::io::internal
