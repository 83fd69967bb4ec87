// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of headed_text_reader.h.
#include "headed_text_reader.h"

#include <pliant/core/number_parser.h>

#include "input_file.h"

namespace pliant::io::internal {

std::vector<std::string> SplitFields(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

void TextLine::Fail(const std::string& problem, const std::string& key, const std::string& value) const {
  throw ConfigError(name + ":" + std::to_string(line) + ": " + problem, ConfigLocation{name, line, "", key, value});
}

HeadedTextReader::HeadedTextReader(const std::string& text, const std::string& name, HeadedTextFormat format)
    : name_(name), format_(format), in_(text) {}

bool HeadedTextReader::Next() {
  std::string raw;
  while (std::getline(in_, raw)) {
    ++line_;
    const TextLine here = at();
    if (line_ == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // a UTF-8 BOM
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (line_ == 1) {
      const std::vector<std::string> f = SplitFields(raw);
      const std::string magic = format_.magic, version = std::to_string(format_.version);
      if (f.empty() || f[0] != magic)
        here.Fail(std::string("not a ") + format_.noun + " file: the first line must be '" + magic + " " + version +
                  "'");
      std::int64_t v = 0;
      if (f.size() != 2 || core::ParseInteger(f[1], &v) != core::NumberStatus::kOk)
        here.Fail("expected '" + magic + " VERSION' with an integer version");
      if (v != format_.version)
        here.Fail(std::string("unsupported ") + format_.noun + " format version " + f[1] +
                  " (this reader reads version " + version + ")");
      continue;
    }
    trimmed_ = Trim(raw);
    if (trimmed_.empty() || trimmed_[0] == '#') continue;
    const std::size_t eq = trimmed_.find('=');
    is_header_ = eq != std::string::npos;
    if (!is_header_) {
      if (first_row_line_ == 0) first_row_line_ = line_;
      return true;
    }
    key_ = Trim(trimmed_.substr(0, eq));
    value_ = Trim(trimmed_.substr(eq + 1));
    if (first_row_line_ != 0)
      here.Fail("header line '" + key_ + " = ...' after the " + format_.rows_noun + " (they start on line " +
                    std::to_string(first_row_line_) + ")",
                key_, value_);
    if (key_.empty()) here.Fail("a header line needs a key before '='");
    const auto [it, inserted] = key_line_.emplace(key_, line_);
    if (!inserted)
      here.Fail("duplicate key '" + key_ + "' (first on line " + std::to_string(it->second) + ")", key_, value_);
    return true;
  }
  return false;
}

}  // namespace pliant::io::internal
