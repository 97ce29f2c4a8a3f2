#include <odeval/output/table.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace odeval::output {

namespace {

std::string format_real(Real x, const char* fmt) {
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// The text of a cell; `precise` keeps every bit (CSV), otherwise 4 digits.
std::string text(const Cell& c, bool precise, const char* empty) {
  return std::visit(
      [&](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return empty;
        } else if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, Real>) {
          if (!std::isfinite(v)) return empty;
          return format_real(v, precise ? "%.17g" : "%.4g");
        } else {
          return v;
        }
      },
      c);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::string md_field(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace

void add_row(Table& t, std::int64_t case_index, std::vector<Cell> row) {
  t.rows.push_back(std::move(row));
  t.case_index.push_back(case_index);
}

std::string to_csv(const Table& t) {
  std::string out;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "," + std::string.
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c) out += ',';
    out += csv_field(t.columns[c]);
  }
  const bool cases = !t.case_index.empty();
  if (cases) out += ",case";
  out += '\n';
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      out += csv_field(text(row[c], true, ""));
    }
    if (cases) {
      out += ',';
      out += std::to_string(t.case_index[r]);
    }
    out += '\n';
  }
  return out;
}

std::string to_markdown(const Table& t) {
  std::string out = "## ";
  out += t.title;
  out += "\n\n|";
  for (const auto& c : t.columns) {
    out += ' ';
    out += md_field(c);
    out += " |";
  }
  out += "\n|";
  for (std::size_t c = 0; c < t.columns.size(); ++c) out += " --- |";
  out += '\n';
  for (const auto& row : t.rows) {
    out += '|';
    for (const auto& cell : row) {
      out += ' ';
      out += md_field(text(cell, false, "-"));
      out += " |";
    }
    out += '\n';
  }
  if (!t.notes.empty()) {
    out += '\n';
    for (const auto& n : t.notes) {
      out += "- ";
      out += n;
      out += '\n';
    }
  }
  return out;
}

std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (t.columns[c] == name) return c;
  }
  throw std::out_of_range("table " + t.name + " has no column '" + name + "'");
}

}  // namespace odeval::output
