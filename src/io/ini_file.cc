// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The INI reader: line parser, typed value conversion, consumption checks and overrides.
#include <pliant/io/ini_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <pliant/core/number_parser.h>

#include "input_file.h"

namespace pliant::io {
namespace {

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
}

bool IsValidName(const std::string& s) { return !s.empty() && std::all_of(s.begin(), s.end(), IsNameChar); }

// Throws ConfigError "file:line: problem" ("file: problem" for line 0) about `section`, if any.
[[noreturn]] void Throw(const std::string& file, int line, const std::string& problem,
                        const std::string& section = "") {
  std::ostringstream out;
  out << file;
  if (line > 0) out << ':' << line;
  out << ": " << problem;
  throw ConfigError(out.str(), ConfigLocation{file, line, section, "", ""});
}

// Splits a list value at spaces, tabs and commas.
std::vector<std::string> SplitList(const std::string& value) {
  std::vector<std::string> tokens;
  std::string token;
  for (const char c : value) {
    if (c == ' ' || c == '\t' || c == ',') {
      if (!token.empty()) tokens.push_back(token);
      token.clear();
    } else {
      token.push_back(c);
    }
  }
  if (!token.empty()) tokens.push_back(token);
  return tokens;
}

// Parses a whole token as a double; returns an empty string on success, else the problem.
std::string ParseDoubleToken(const std::string& token, InfPolicy inf, double* out) {
  const core::NumberStatus status = core::ParseDouble(token, out, inf);
  return status == core::NumberStatus::kOk ? std::string() : core::Describe(status);
}

std::string ParseIntToken(const std::string& token, int* out) {
  const core::NumberStatus status = core::ParseInteger(token, out);
  return status == core::NumberStatus::kOk ? std::string() : core::Describe(status, /*integer=*/true);
}

}  // namespace

// ------------------------------------------------------------------------------------ IniEntry

std::string IniEntry::Where() const {
  std::ostringstream out;
  out << file;
  if (!override_text.empty()) {
    out << ": override '" << override_text << "'";
  } else {
    out << ':' << line;
  }
  return out.str();
}

void IniEntry::Fail(const std::string& problem) const {
  const std::string message = Where() + ": [" + section + "] " + key + " = '" + value + "': " + problem;
  throw ConfigError(message, ConfigLocation{file, line, section, key, value});
}

std::string IniEntry::AsString() const {
  if (value.empty()) Fail("expected a non-empty value");
  return value;
}

double IniEntry::AsDouble(InfPolicy inf) const {
  double v = 0.0;
  const std::string problem = ParseDoubleToken(value, inf, &v);
  if (!problem.empty()) Fail(problem);
  return v;
}

std::vector<double> IniEntry::AsDoubles(std::size_t n) const {
  const std::vector<std::string> tokens = SplitList(value);
  if (tokens.size() != n) Fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(tokens.size()));
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string problem = ParseDoubleToken(tokens[i], InfPolicy::kReject, &out[i]);
    if (!problem.empty()) Fail("item " + std::to_string(i + 1) + " '" + tokens[i] + "': " + problem);
  }
  return out;
}

int IniEntry::AsInt() const {
  int v = 0;
  const std::string problem = ParseIntToken(value, &v);
  if (!problem.empty()) Fail(problem);
  return v;
}

std::vector<int> IniEntry::AsInts(std::size_t n) const {
  const std::vector<std::string> tokens = SplitList(value);
  if (tokens.size() != n) Fail("expected " + std::to_string(n) + " integers, got " + std::to_string(tokens.size()));
  std::vector<int> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string problem = ParseIntToken(tokens[i], &out[i]);
    if (!problem.empty()) Fail("item " + std::to_string(i + 1) + " '" + tokens[i] + "': " + problem);
  }
  return out;
}

bool IniEntry::AsBool() const {
  if (value == "true" || value == "1" || value == "yes" || value == "on") return true;
  if (value == "false" || value == "0" || value == "no" || value == "off") return false;
  Fail("expected true/false, 1/0, yes/no or on/off");
}

std::size_t IniEntry::AsChoice(const std::vector<std::string>& choices) const {
  const auto it = std::find(choices.begin(), choices.end(), value);
  if (it != choices.end()) return static_cast<std::size_t>(it - choices.begin());
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail("expected one of: " + list);
}

// ---------------------------------------------------------------------------------- IniSection

bool IniSection::Has(const std::string& key) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const IniEntry& e) { return e.key == key; });
}

const IniEntry* IniSection::Find(const std::string& key) const {
  for (const IniEntry& e : entries_) {
    if (e.key == key) {
      e.consumed = true;
      return &e;
    }
  }
  return nullptr;
}

const IniEntry& IniSection::Get(const std::string& key) const {
  const IniEntry* e = Find(key);
  if (e == nullptr) Fail("is missing required key '" + key + "'");
  return *e;
}

std::string IniSection::Where() const { return file_ + ":" + std::to_string(line_) + ": [" + name_ + "]"; }

void IniSection::Fail(const std::string& problem) const { Throw(file_, line_, "[" + name_ + "] " + problem, name_); }

void IniSection::CheckAllConsumed() const {
  for (const IniEntry& e : entries_) {
    if (e.consumed) continue;
    const std::string message = e.Where() + ": unknown key '" + e.key + "' in [" + name_ + "]";
    throw ConfigError(message, ConfigLocation{file_, e.line, name_, e.key, e.value});
  }
}

void IniSection::Add(IniEntry entry) {
  if (!allow_repeated_keys_) {
    for (const IniEntry& e : entries_) {
      if (e.key == entry.key)
        Throw(file_, entry.line,
              "duplicate key '" + entry.key + "' in [" + name_ + "] (first at line " + std::to_string(e.line) + ")");
    }
  }
  entries_.push_back(std::move(entry));
}

void IniSection::Override(const std::string& key, const std::string& value, const std::string& override_text) {
  IniEntry* found = nullptr;
  for (IniEntry& e : entries_) {
    if (e.key != key) continue;
    if (found != nullptr)
      Throw(file_, 0,
            "override '" + override_text + "': key '" + key + "' is repeated in [" + name_ +
                "], so an override would be ambiguous");
    found = &e;
  }
  if (found == nullptr) {
    IniEntry e;
    e.file = file_;
    e.section = name_;
    e.key = key;
    entries_.push_back(std::move(e));
    found = &entries_.back();
  }
  found->value = value;
  found->line = 0;  // the value no longer comes from a line of the file
  found->override_text = override_text;
}

// ------------------------------------------------------------------------------------- IniFile

IniFile IniFile::Load(const std::string& path, const IniParseOptions& options) {
  if (const std::optional<std::string> why = internal::NotARegularFile(path)) {
    if (*why == "a directory") throw FileError(path, "cannot read file: it is a directory");
    throw FileError(path, "cannot open file: " + *why);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open file for reading");
  std::string text;
  char buffer[4096];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw FileError(path,
                      "file is larger than " + std::to_string(kMaxFileBytes) + " bytes; not a configuration file?");
  }
  if (in.bad()) throw FileError(path, "read error");
  return Parse(text, path, options);
}

IniFile IniFile::Parse(const std::string& text, const std::string& name, const IniParseOptions& options) {
  IniFile ini(name);
  const auto allows_repeats = [&](const std::string& section) {
    const auto& list = options.repeated_key_sections;
    return std::find(list.begin(), list.end(), section) != list.end();
  };
  IniSection* current = nullptr;
  bool any_content = false;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    ++line_number;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string raw = text.substr(pos, end - pos);
    pos = end + 1;
    if (line_number == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);
    if (raw.find('\0') != std::string::npos) Throw(name, line_number, "NUL byte in line (binary file?)");
    std::string line = internal::Trim(raw);
    if (line.empty()) continue;
    any_content = true;
    if (line[0] == '#' || line[0] == ';') continue;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line = internal::Trim(line.substr(0, hash));
    if (line[0] == '[') {
      if (line.back() != ']') Throw(name, line_number, "malformed section header '" + line + "' (missing ']')");
      const std::string section = internal::Trim(line.substr(1, line.size() - 2));
      if (!IsValidName(section))
        Throw(name, line_number, "malformed section name '[" + section + "]' (use letters, digits, '_', '.', '-')");
      IniSection* existing = ini.MutableSection(section);
      if (existing != nullptr) {
        if (!allows_repeats(section))
          Throw(name, line_number,
                "duplicate section [" + section + "] (first at line " + std::to_string(existing->line()) + ")");
        current = existing;
      } else {
        ini.sections_.emplace_back(name, section, line_number, allows_repeats(section));
        current = &ini.sections_.back();
      }
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
      Throw(name, line_number, "malformed line '" + line + "' (expected 'key = value' or '[section]')");
    IniEntry entry;
    entry.file = name;
    entry.key = internal::Trim(line.substr(0, eq));
    entry.value = internal::Trim(line.substr(eq + 1));
    entry.line = line_number;
    if (!IsValidName(entry.key))
      Throw(name, line_number, "malformed key '" + entry.key + "' (use letters, digits, '_', '.', '-')");
    if (current == nullptr) Throw(name, line_number, "key '" + entry.key + "' appears before any [section]");
    entry.section = current->name();
    current->Add(std::move(entry));
  }
  if (ini.sections_.empty()) Throw(name, 0, any_content ? "no [section] in file" : "file is empty");
  return ini;
}

IniSection* IniFile::MutableSection(const std::string& name) {
  for (IniSection& s : sections_)
    if (s.name() == name) return &s;
  return nullptr;
}

const IniSection* IniFile::FindSection(const std::string& name) const {
  for (const IniSection& s : sections_) {
    if (s.name() == name) {
      s.MarkConsumed();
      return &s;
    }
  }
  return nullptr;
}

const IniSection& IniFile::GetSection(const std::string& name) const {
  const IniSection* s = FindSection(name);
  if (s == nullptr) Throw(name_, 0, "missing required section [" + name + "]");
  return *s;
}

std::vector<const IniSection*> IniFile::SectionsWithPrefix(const std::string& prefix) const {
  std::vector<const IniSection*> out;
  for (const IniSection& s : sections_)
    if (s.name().rfind(prefix, 0) == 0) out.push_back(&s);
  return out;
}

void IniFile::CheckAllConsumed() const {
  for (const IniSection& s : sections_) {
    if (!s.consumed()) Throw(name_, s.line(), "unknown section [" + s.name() + "]");
    s.CheckAllConsumed();
  }
}

void IniFile::ApplyOverrides(const std::vector<std::string>& overrides) {
  for (const std::string& spec : overrides) {
    const std::string what = "override '" + spec + "'";
    const std::size_t colon = spec.find(':');
    const std::size_t eq = colon == std::string::npos ? std::string::npos : spec.find('=', colon + 1);
    if (colon == std::string::npos || eq == std::string::npos)
      Throw(name_, 0, what + ": expected SECTION:KEY=VALUE, e.g. problem:start.x=0.1");
    const std::string section = internal::Trim(spec.substr(0, colon));
    const std::string key = internal::Trim(spec.substr(colon + 1, eq - colon - 1));
    const std::string value = internal::Trim(spec.substr(eq + 1));
    if (!IsValidName(section)) Throw(name_, 0, what + ": malformed section name '" + section + "'");
    if (!IsValidName(key)) Throw(name_, 0, what + ": malformed key '" + key + "'");
    IniSection* s = MutableSection(section);
    if (s == nullptr) Throw(name_, 0, what + ": unknown section [" + section + "] (not in the file)");
    s->Override(key, value, spec);
  }
}

}  // namespace pliant::io
