#pragma once
// A JSON value together with where it sits (a JSON pointer) and in which
// file, so that every check on an input file can say where it failed, what it
// found and what it expected. Used by the scene reader and the gates-file
// reader; each passes the exception it throws.

#include <odeval/core/real.hpp>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace odeval::json_input {

// Throws the reader's own exception type with the full message.
using RaiseError = void (*)(const std::string& message);

class Node {
 public:
  Node(const nlohmann::json& value, std::string_view source, std::string pointer, RaiseError raise)
      : value_(&value), source_(source), pointer_(std::move(pointer)), raise_(raise) {}

  [[nodiscard]] const nlohmann::json& value() const { return *value_; }
  [[nodiscard]] std::string_view source() const { return source_; }
  // The JSON pointer of this value; "" is the whole document.
  [[nodiscard]] const std::string& pointer() const { return pointer_; }
  // The pointer as shown in messages ("/" for the root).
  [[nodiscard]] std::string where() const { return pointer_.empty() ? "/" : pointer_; }

  // Throws through `raise`: "<source>: <pointer>: <what>".
  [[noreturn]] void fail(const std::string& what) const;
  // "expected <expected>, found <what this value is>".
  [[noreturn]] void fail_expected(const std::string& expected) const;

  // Objects. `expect_object` rejects keys outside `allowed` with a did-you-mean.
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] Node at(std::string_view key) const;  // required key
  [[nodiscard]] std::optional<Node> find(std::string_view key) const;

  // Arrays.
  void expect_array() const;
  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] Node operator[](std::size_t i) const;

  // Scalars; each checks its type and range.
  [[nodiscard]] Real finite() const;
  [[nodiscard]] Real positive() const;      // finite, > 0
  [[nodiscard]] Real non_negative() const;  // finite, >= 0
  [[nodiscard]] Vec3 vec3() const;          // three finite numbers
  [[nodiscard]] long long integer() const;
  [[nodiscard]] Index index(Index count, std::string_view what = "a particle index") const;  // in [0, count)
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] std::string string() const;
  // One of `choices`, with a did-you-mean.
  [[nodiscard]] std::string choice(std::initializer_list<std::string_view> choices) const;

  // "a number (-1)", "a string (\"one\")", "an array of 2", ...
  [[nodiscard]] std::string describe() const;

 private:
  const nlohmann::json* value_;
  std::string_view source_;
  std::string pointer_;
  RaiseError raise_;
  [[noreturn]] void raise(const std::string& message) const;
};

// "<source>:<line>:<column>" of a byte offset into the text.
[[nodiscard]] std::string text_position(std::string_view text, std::string_view source, std::size_t offset);

// Parses a JSON document; malformed JSON and numbers beyond a double are
// raised with the line and column.
[[nodiscard]] nlohmann::json parse_json(std::string_view text, std::string_view source, RaiseError raise);

// Appends a key to a JSON pointer, escaping '~' and '/' (RFC 6901).
[[nodiscard]] std::string pointer_append(const std::string& pointer, std::string_view key);

}  // namespace odeval::json_input
