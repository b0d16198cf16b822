#include "studies/casemesh/mfix_keywords.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::casemesh {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  return std::string(s.substr(a, s.find_last_not_of(" \t\r") - a + 1));
}

// The line up to its comment, and a copy with quoted text blanked (so that neither `#`, `!` nor
// `key =` inside a string is taken for syntax).
std::pair<std::string, std::string> code_of(const std::string& line) {
  std::string code, masked;
  char quote = 0;
  for (const char c : line) {
    if (!quote && (c == '#' || c == '!')) break;
    if (quote) {
      masked += c == quote ? c : '_';
      if (c == quote) quote = 0;
    } else {
      if (c == '\'' || c == '"') quote = c;
      masked += c;
    }
    code += c;
  }
  return {code, masked};
}

// At most this many values in one assignment, repeats expanded (MFiX's arrays are far shorter).
constexpr std::size_t kMaxValues = 1000000;

// Values separated by blanks or commas, strings kept whole, `n*v` expanded to n copies of v.
std::vector<std::string> values_of(const std::string& text, const std::string& where) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == ',') {
      ++i;
      continue;
    }
    std::size_t j = i;
    if (text[i] == '\'' || text[i] == '"') {
      j = text.find(text[i], i + 1);
      j = j == std::string::npos ? text.size() : j + 1;
    } else {
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ',') ++j;
    }
    std::string token = text.substr(i, j - i);
    static const std::regex repeat(R"(^([0-9]+)\*(.+)$)");
    std::smatch m;
    if (std::regex_match(token, m, repeat)) {
      const std::string count = m[1].str();
      if (count.size() > 7 || out.size() + std::stoul(count) > kMaxValues)
        throw core::InputError(where, token, "repeats past a million values");
      out.insert(out.end(), std::stoul(count), m[2].str());
    } else {
      out.push_back(token);
    }
    i = j;
  }
  return out;
}

// A value as namelist input writes one (repeats already expanded): a number, a logical such as
// .true. (both start with a sign, a digit or a dot) or a quoted string.
bool looks_like_value(const std::string& token) {
  return !token.empty() && std::string_view("+-.0123456789'\"").find(token.front()) != std::string_view::npos;
}

std::string unquoted(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '\'' || v.front() == '"') && v.back() == v.front()) return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

int MfixKeywords::first_index(const std::string& key) {
  static const char* const zero_based[] = {"cpx", "cpy", "cpz", "dx", "dy", "dz"};
  return std::find(std::begin(zero_based), std::end(zero_based), key) != std::end(zero_based) ? 0 : 1;
}

MfixKeywords MfixKeywords::read(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::InputError("--mfix", path.string(), "must be a readable MFiX project file (.mfx or mfix.dat)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw core::InputError("--mfix", path.string(), "cannot be read");
  return parse(text.str(), path.filename().string());
}

MfixKeywords MfixKeywords::parse(std::string_view text, const std::string& source) {
  MfixKeywords k;
  k.source_ = source;
  static const std::regex head(R"(([A-Za-z_][A-Za-z0-9_]*)\s*(\(([^()=]*)\))?\s*=)");
  std::string last_key;
  Index next;
  std::istringstream lines{std::string(text)};
  std::string line;
  bool in_block = false;
  for (int n = 1; std::getline(lines, line); ++n) {
    // Chemical reaction blocks @(RXNS) ... @(END) and the THERMO DATA that may close a file are
    // not keywords.
    const std::string word = lower(trim(line));
    if (word.rfind("@(", 0) == 0) {
      in_block = word.rfind("@(end)", 0) != 0;
      continue;
    }
    if (in_block) continue;
    if (word.rfind("thermo data", 0) == 0) break;
    const auto [code, masked] = code_of(line);
    std::vector<std::smatch> heads;
    for (auto it = std::sregex_iterator(masked.begin(), masked.end(), head); it != std::sregex_iterator(); ++it)
      heads.push_back(*it);
    if (heads.empty()) {
      const auto more = values_of(code, fmt::format("{}:{}", source, n));
      if (more.empty()) continue;
      // A line of values continues the array assigned before it; anything else is not MFiX input.
      if (last_key.empty() || !std::all_of(more.begin(), more.end(), looks_like_value))
        throw core::InputError(fmt::format("{}:{}", source, n), trim(code), "is not a `key = value` line");
      k.assign(last_key, next, more, n);
      next[0] += static_cast<int>(more.size());
      continue;
    }
    if (!trim(code.substr(0, static_cast<std::size_t>(heads.front().position()))).empty())
      throw core::InputError(fmt::format("{}:{}", source, n), trim(code), "is not a `key = value` line");
    for (std::size_t h = 0; h < heads.size(); ++h) {
      const auto begin = static_cast<std::size_t>(heads[h].position() + heads[h].length());
      const auto end = h + 1 < heads.size() ? static_cast<std::size_t>(heads[h + 1].position()) : code.size();
      const std::string key = lower(heads[h][1].str());
      Index index;
      std::size_t room = 0;  // the values a section (a:b) has room for; 0: any number
      if (heads[h][2].matched) {
        for (const auto& part : values_of(heads[h][3].str(), fmt::format("{}:{} {}", source, n, key))) {
          // An index or a section a:b (Fortran namelist input), whose values fill a, a + 1, ...
          const auto colon = part.find(':');
          const std::string low = part.substr(0, colon), high = colon == std::string::npos ? "" : part.substr(colon + 1);
          char* stop = nullptr;
          const long a = std::strtol(low.c_str(), &stop, 10);
          bool ok = !low.empty() && *stop == '\0' && a >= -1000000 && a <= 1000000;
          if (ok && colon != std::string::npos) {
            const long b = std::strtol(high.c_str(), &stop, 10);
            ok = !high.empty() && *stop == '\0' && b >= a && b - a < 1000000;
            if (ok && index.empty()) room = static_cast<std::size_t>(b - a + 1);
          }
          if (!ok)
            throw core::InputError(fmt::format("{}:{} {}", source, n, key), heads[h][3].str(),
                                   "must be whole-number indices, as key(1), key(2,1) or key(1:3)");
          index.push_back(static_cast<int>(a));
        }
      }
      const auto values = values_of(code.substr(begin, end - begin), fmt::format("{}:{} {}", source, n, key));
      if (values.empty()) throw core::InputError(fmt::format("{}:{} {}", source, n, key), "", "has no value after `=`");
      if (room && values.size() > room)
        throw core::InputError(fmt::format("{}:{} {}", source, n, key), heads[h][3].str(),
                               fmt::format("has room for {} values, not {}", room, values.size()));
      if (index.empty() && values.size() > 1) index = {first_index(key)};
      k.assign(key, index, values, n);
      last_key = key;
      next = index.empty() ? Index{first_index(key) + 1} : index;
      if (!index.empty()) next[0] += static_cast<int>(values.size());
    }
  }
  return k;
}

void MfixKeywords::assign(const std::string& key, Index index, const std::vector<std::string>& values, int line) {
  auto& slot = entries_[key];
  if (index.empty()) {
    slot[{}] = {values.front(), line};
    return;
  }
  for (const auto& v : values) {
    slot[index] = {v, line};
    ++index[0];
  }
}

const MfixKeywords::Entry* MfixKeywords::find(const std::string& key, const Index& index) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  const auto& slot = it->second;
  if (const auto e = slot.find(index); e != slot.end()) return &e->second;
  // key = v stands for key(first) = v, and key(first) for key.
  const Index first{first_index(key)};
  if (index.empty()) {
    if (const auto e = slot.find(first); e != slot.end()) return &e->second;
  } else if (index == first) {
    if (const auto e = slot.find(Index{}); e != slot.end()) return &e->second;
  }
  return nullptr;
}

bool MfixKeywords::has(const std::string& key) const { return entries_.count(key) > 0; }

std::vector<MfixKeywords::Index> MfixKeywords::indices(const std::string& key) const {
  std::vector<Index> out;
  const auto it = entries_.find(key);
  if (it == entries_.end()) return out;
  for (const auto& [index, entry] : it->second) out.push_back(index.empty() ? Index{first_index(key)} : index);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string MfixKeywords::where(const std::string& key, const Index& index) const {
  std::string name = key;
  if (!index.empty()) {
    name += "(";
    for (std::size_t i = 0; i < index.size(); ++i) name += (i ? "," : "") + std::to_string(index[i]);
    name += ")";
  }
  const Entry* e = find(key, index);
  return e ? fmt::format("{}:{} {}", source_, e->line, name) : fmt::format("{} {}", source_, name);
}

std::optional<double> MfixKeywords::number(const std::string& key, const Index& index) const {
  const Entry* e = find(key, index);
  if (!e) return std::nullopt;
  std::string s = e->value;
  std::replace_if(s.begin(), s.end(), [](char c) { return c == 'd' || c == 'D'; }, 'e');  // 1.0d-3
  char* stop = nullptr;
  const double v = std::strtod(s.c_str(), &stop);
  if (s.empty() || *stop != '\0' || !std::isfinite(v))
    throw core::InputError(where(key, index), unquoted(e->value), "must be a number");
  return v;
}

std::optional<int> MfixKeywords::integer(const std::string& key, const Index& index) const {
  const auto v = number(key, index);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || std::abs(*v) > 1e9)
    throw core::InputError(where(key, index), find(key, index)->value, "must be a whole number");
  return static_cast<int>(*v);
}

std::optional<bool> MfixKeywords::logical(const std::string& key, const Index& index) const {
  const Entry* e = find(key, index);
  if (!e) return std::nullopt;
  const std::string v = lower(e->value);
  if (v == ".true." || v == ".t." || v == "t" || v == "true") return true;
  if (v == ".false." || v == ".f." || v == "f" || v == "false") return false;
  throw core::InputError(where(key, index), e->value, "must be a logical, .True. or .False.");
}

std::optional<std::string> MfixKeywords::text(const std::string& key, const Index& index) const {
  const Entry* e = find(key, index);
  if (!e) return std::nullopt;
  return unquoted(e->value);
}

}  // namespace cfddem::casemesh
