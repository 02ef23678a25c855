// A JSON value written as it is made, token by token: as text (JsonText, the oracle's answer
// lines, without a JSON value between) or as a nlohmann::json value (JsonValueSink, for every
// other user of an answer: explain, the Python module, reports). Both give the same JSON text as
// nlohmann's dump of the value (keys sorted, doubles in shortest round-trip form, strings as
// nlohmann escapes them), so the answers read the same whichever way they were written
// (docs/speed.md, "The oracle's lines").
#pragma once

#include <concepts>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ranges>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace regrasp {

/// Where a JSON value goes. Inside an object each value follows its key(); fields may come in any
/// order, but no key twice (std::logic_error). Writing stops with an exception wherever the value
/// cannot be made (an InputError, say): what was written so far is then left unused.
class JsonSink {
 public:
  virtual ~JsonSink() = default;
  virtual void begin_object() = 0;
  virtual void end_object() = 0;
  virtual void begin_array() = 0;
  virtual void end_array() = 0;
  virtual void key(std::string_view name) = 0;
  virtual void string(std::string_view text) = 0;
  virtual void signed_number(std::int64_t n) = 0;
  virtual void unsigned_number(std::uint64_t n) = 0;
  virtual void number(double x) = 0;
  virtual void boolean(bool b) = 0;
  virtual void null() = 0;
  /// A whole value made elsewhere.
  virtual void value(const nlohmann::json& v) = 0;

  /// A value of a plain type: bool, an integer, a double, a text, nullptr, a JSON value, or a
  /// range of these (an array).
  template <class T>
  void write(const T& v) {
    if constexpr (std::same_as<T, nlohmann::json>)
      value(v);
    else if constexpr (std::same_as<T, bool>)
      boolean(v);
    else if constexpr (std::same_as<T, std::nullptr_t>)
      null();
    else if constexpr (std::integral<T> && std::is_signed_v<T>)
      signed_number(static_cast<std::int64_t>(v));
    else if constexpr (std::integral<T>)
      unsigned_number(static_cast<std::uint64_t>(v));
    else if constexpr (std::floating_point<T>)
      number(static_cast<double>(v));
    else if constexpr (std::convertible_to<const T&, std::string_view>)
      string(std::string_view(v));
    else {
      static_assert(std::ranges::range<T>, "a JSON value of a plain type, or a range of them");
      begin_array();
      for (const auto& e : v) write(e);
      end_array();
    }
  }
  /// key(name), then the value.
  template <class T>
  void field(std::string_view name, const T& v) {
    key(name);
    write(v);
  }
};

/// The value as JSON text, as nlohmann's dump(-1, ' ', false, error_handler_t::replace) writes it:
/// an object's fields sorted by key when it ends.
class JsonText final : public JsonSink {
 public:
  void begin_object() override;
  void end_object() override;
  void begin_array() override;
  void end_array() override;
  void key(std::string_view name) override;
  void string(std::string_view text) override;
  void signed_number(std::int64_t n) override;
  void unsigned_number(std::uint64_t n) override;
  void number(double x) override;
  void boolean(bool b) override;
  void null() override;
  void value(const nlohmann::json& v) override;

  /// The text written since the last take() or clear() (a whole value); the writer starts
  /// afresh, its buffers kept.
  std::string take();
  /// Everything written so far dropped (a value left half-written, say).
  void clear();

 private:
  struct Field {
    std::size_t begin;  ///< where its `"key":` starts
    std::size_t key_size;
  };
  struct Level {
    bool object = false;
    std::size_t begin = 0;  ///< just after its opening bracket
    std::size_t count = 0;
    std::vector<Field> fields;  ///< an object's, in the order written
  };
  void before_value();
  void open(bool object);
  void sort_fields(Level& level);
  std::string text_;
  std::vector<Level> levels_;  // levels_[0 .. depth_) are open; kept to reuse their storage
  std::size_t depth_ = 0;
  std::string scratch_;
};

/// The value as a nlohmann::json.
class JsonValueSink final : public JsonSink {
 public:
  JsonValueSink() = default;
  /// Fields written at the top level go into `object` (a JSON object) instead of a new value.
  explicit JsonValueSink(nlohmann::json& object);
  void begin_object() override;
  void end_object() override;
  void begin_array() override;
  void end_array() override;
  void key(std::string_view name) override;
  void string(std::string_view text) override;
  void signed_number(std::int64_t n) override;
  void unsigned_number(std::uint64_t n) override;
  void number(double x) override;
  void boolean(bool b) override;
  void null() override;
  void value(const nlohmann::json& v) override;

  /// The value written (the whole of it), and a fresh start.
  nlohmann::json take();

 private:
  // Where the next value goes: a fresh slot in the innermost array or at the innermost key.
  nlohmann::json& slot();
  nlohmann::json root_;
  nlohmann::json* top_object_ = nullptr;  // the constructor's object, when given
  std::vector<nlohmann::json*> open_;
  std::string key_;
};

}  // namespace regrasp
