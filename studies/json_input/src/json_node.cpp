#include <odeval/json_input/json_node.hpp>

#include <odeval/core/number_text.hpp>
#include <odeval/json_input/did_you_mean.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace odeval::json_input {

namespace {

using nlohmann::json;

std::string value_text(const json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

}  // namespace

std::string pointer_append(const std::string& pointer, std::string_view key) {
  std::string out = pointer + "/";
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string text_position(std::string_view text, std::string_view source, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    column = text[i] == '\n' ? 1 : column + 1;
    line += text[i] == '\n' ? 1 : 0;
  }
  return std::string(source) + ":" + std::to_string(line) + ":" + std::to_string(column);
}

nlohmann::json parse_json(std::string_view text, std::string_view source, RaiseError raise) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports the byte after the offending token; keep its
    // explanation of what it found and what it expected.
    std::string why = e.what();
    const std::size_t cut = why.find(": ", why.find("parse error"));
    if (cut != std::string::npos) why = why.substr(cut + 2);
    raise(text_position(text, source, e.byte == 0 ? 0 : e.byte - 1) + ": malformed JSON: " + why);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double (1e999): nlohmann names the
    // literal but not its place, so find it in the text.
    std::string why = e.what();
    const std::size_t open = why.find('\'');
    const std::size_t close = why.rfind('\'');
    const std::string literal = open < close ? why.substr(open + 1, close - open - 1) : std::string();
    const std::size_t at = literal.empty() ? std::string_view::npos : text.find(literal);
    raise((at == std::string_view::npos ? std::string(source) : text_position(text, source, at)) +
          ": number out of range: expected a finite number (a double), found " + (literal.empty() ? why : literal));
  }
  throw std::logic_error("input error not raised");  // unreachable: raise throws
}

void Node::raise(const std::string& message) const {
  raise_(message);
  // A raise function that returns is a bug in the reader that passed it.
  throw std::logic_error("input error not raised: " + message);
}

void Node::fail(const std::string& what) const { raise(std::string(source_) + ": " + where() + ": " + what); }

void Node::fail_expected(const std::string& expected) const { fail("expected " + expected + ", found " + describe()); }

std::string Node::describe() const {
  const json& v = *value_;
  if (v.is_number()) return "the number " + value_text(v);
  if (v.is_string()) return "a string (" + value_text(v) + ")";
  if (v.is_boolean()) return std::string("the boolean ") + (v.get<bool>() ? "true" : "false");
  if (v.is_null()) return "null";
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " (" + value_text(v) + ")";
  return "an object (" + value_text(v) + ")";
}

void Node::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail_expected("an object");
  const std::vector<std::string_view> keys(allowed);
  for (const auto& item : value_->items()) {
    bool known = false;
    for (std::string_view k : keys) known = known || k == item.key();
    if (!known) {
      raise(std::string(source_) + ": " + pointer_append(pointer_, item.key()) + ": unknown key '" + item.key() + "'" +
            did_you_mean(item.key(), keys) + " (expected one of: " + join_names(keys) + ")");
    }
  }
}

bool Node::has(std::string_view key) const { return value_->contains(key); }

Node Node::at(std::string_view key) const {
  const auto it = value_->find(key);
  if (it == value_->end()) fail("missing required key '" + std::string(key) + "'");
  return {*it, source_, pointer_append(pointer_, key), raise_};
}

std::optional<Node> Node::find(std::string_view key) const {
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return Node(*it, source_, pointer_append(pointer_, key), raise_);
}

void Node::expect_array() const {
  if (!value_->is_array()) fail_expected("an array");
}

std::size_t Node::size() const {
  expect_array();
  return value_->size();
}

Node Node::operator[](std::size_t i) const {
  return {(*value_)[i], source_, pointer_ + "/" + std::to_string(i), raise_};
}

Real Node::finite() const {
  if (!value_->is_number()) fail_expected("a number");
  const Real x = value_->get<Real>();
  if (!std::isfinite(x)) fail_expected("a finite number");
  return x;
}

Real Node::positive() const {
  if (!value_->is_number()) fail_expected("a finite number > 0");
  const Real x = value_->get<Real>();
  if (!std::isfinite(x) || x <= 0) fail_expected("a finite number > 0");
  return x;
}

Real Node::non_negative() const {
  if (!value_->is_number()) fail_expected("a finite number >= 0");
  const Real x = value_->get<Real>();
  if (!std::isfinite(x) || x < 0) fail_expected("a finite number >= 0");
  return x;
}

Vec3 Node::vec3() const {
  if (!value_->is_array() || value_->size() != 3) fail_expected("an array of 3 numbers [x, y, z]");
  Vec3 out;
  for (std::size_t c = 0; c < 3; ++c) out[static_cast<Index>(c)] = (*this)[c].finite();
  return out;
}

long long Node::integer() const {
  if (!value_->is_number_integer()) fail_expected("an integer");
  // nlohmann keeps an integer above 2^63 - 1 as unsigned; as a long long it
  // would wrap around to a negative number.
  if (value_->is_number_unsigned() && value_->get<unsigned long long>() > std::numeric_limits<long long>::max()) {
    fail_expected("an integer below 2^63");
  }
  return value_->get<long long>();
}

Index Node::index(Index count, std::string_view what) const {
  const std::string expected = std::string(what) + " (an integer in [0, " + std::to_string(count) + "))";
  if (!value_->is_number_integer()) fail_expected(expected);
  const long long i = value_->get<long long>();
  if (i < 0 || i >= count) fail_expected(expected);
  return static_cast<Index>(i);
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail_expected("true or false");
  return value_->get<bool>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail_expected("a string");
  return value_->get<std::string>();
}

std::string Node::choice(std::initializer_list<std::string_view> choices) const {
  const std::vector<std::string_view> all(choices);
  std::string list;
  for (std::string_view c : all) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  const std::string s = value_->is_string() ? value_->get<std::string>() : std::string();
  for (std::string_view c : all) {
    if (value_->is_string() && c == s) return s;
  }
  if (value_->is_string())
    fail("unknown value '" + s + "'" + did_you_mean(s, all) + " (expected one of: " + list + ")");
  fail_expected("one of " + list);
}

}  // namespace odeval::json_input
