#pragma once
// The keywords of an MFiX project file (.mfx, as the MFiX GUI writes it, or the older mfix.dat),
// whose syntax is that of Fortran namelist input as MFiX reads it: `key = value`, `key(i) = value`,
// `key(i,j) = v1 v2 ...` (the values fill consecutive first indices from i), `key(a:b) = ...` (a
// section, at most b - a + 1 values), `key = v1 v2 ...` (an array from its first index), `n*v`
// for n repeats, several assignments on a line, a line of values continuing the array before.
// Comments run from `#` or `!` outside quotes to the end of the line (so the GUI's `#!MFIX-GUI`
// lines are comments); reaction blocks @(RXNS) .. @(END) and closing THERMO DATA are skipped.
// Keys are case-insensitive.
// The keywords themselves are documented in MFiX's model/init_namelist.f.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::casemesh {

class MfixKeywords {
 public:
  using Index = std::vector<int>;  // {} for a scalar, {i} or {i, j} for an array element

  // Throws core::InputError naming the file and line for a line it cannot read.
  static MfixKeywords parse(std::string_view text, const std::string& source);
  static MfixKeywords read(const std::filesystem::path& path);

  bool has(const std::string& key) const;
  // The indices given for `key`, in order; an assignment without an index counts as the array's
  // first index (0 for the control points cpx and the cell sizes dx, 1 for every other array).
  std::vector<Index> indices(const std::string& key) const;

  // The value of key(index), or none; each throws core::InputError naming the file, line and key
  // when the value is not of the type asked for.
  std::optional<double> number(const std::string& key, const Index& index = {}) const;
  std::optional<int> integer(const std::string& key, const Index& index = {}) const;
  std::optional<bool> logical(const std::string& key, const Index& index = {}) const;
  std::optional<std::string> text(const std::string& key, const Index& index = {}) const;

  // "mfix.mfx:12 imax" for messages.
  std::string where(const std::string& key, const Index& index = {}) const;
  const std::string& source() const noexcept { return source_; }

  static int first_index(const std::string& key);

 private:
  struct Entry {
    std::string value;
    int line;
  };
  const Entry* find(const std::string& key, const Index& index) const;
  void assign(const std::string& key, Index index, const std::vector<std::string>& values, int line);

  std::string source_;
  std::map<std::string, std::map<Index, Entry>> entries_;
};

}  // namespace cfddem::casemesh
