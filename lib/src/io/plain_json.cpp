#include "regrasp/io/plain_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

// Thrown inside the reader where the text is not plain; read_plain_json turns it into nullopt.
struct Declined {};

// A recursive descent over the text, building the value as it goes. Every test that declines
// is one of the strict passes' refusals or a case left to them (an escape, a byte outside
// printable ASCII in a string, an integer that might not fit): a declined text is only read
// twice, never answered differently.
class PlainReader {
 public:
  PlainReader(std::string_view text, json::json_sax_t* first_pass) : text_(text), pass_(first_pass) {}

  json read() {
    json value;
    read_value(value, 0);
    skip_space();
    if (at_ != text_.size()) throw Declined{};
    return value;
  }

 private:
  // A SAX event's answer: false stops the value.
  static void require(bool accepted) {
    if (!accepted) throw Declined{};
  }
  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r'))
      ++at_;
  }
  char next() {
    skip_space();
    if (at_ == text_.size()) throw Declined{};
    return text_[at_];
  }
  void expect(char c) {
    if (next() != c) throw Declined{};
    ++at_;
  }

  void read_value(json& out, int depth) {
    switch (next()) {
      case '{':
        return read_object(out, depth + 1);
      case '[':
        return read_array(out, depth + 1);
      case '"': {
        std::string s = read_string();
        if (pass_) require(pass_->string(s));
        out = std::move(s);
        return;
      }
      case 't':
        return read_literal("true", out, true);
      case 'f':
        return read_literal("false", out, false);
      case 'n':
        return read_literal("null", out, nullptr);
      default:
        return read_number(out);
    }
  }

  template <typename Value>
  void read_literal(std::string_view word, json& out, Value value) {
    if (text_.substr(at_, word.size()) != word) throw Declined{};
    at_ += word.size();
    if (pass_) {
      if constexpr (std::is_same_v<Value, bool>)
        require(pass_->boolean(value));
      else
        require(pass_->null());
    }
    out = value;
  }

  void read_object(json& out, int depth) {
    if (depth > kMaxJsonDepth) throw Declined{};
    ++at_;
    if (pass_) require(pass_->start_object(static_cast<std::size_t>(-1)));
    out = json::object();
    json::object_t& fields = out.get_ref<json::object_t&>();
    read_entries('}', [&] {
      if (next() != '"') throw Declined{};
      std::string key = read_string();
      if (pass_) require(pass_->key(key));
      expect(':');
      const auto [field, inserted] = fields.emplace(std::move(key), json());
      if (!inserted) throw Declined{};  // a key twice: the passes name it
      read_value(field->second, depth);
    });
    if (pass_) require(pass_->end_object());
  }

  void read_array(json& out, int depth) {
    if (depth > kMaxJsonDepth) throw Declined{};
    ++at_;
    if (pass_) require(pass_->start_array(static_cast<std::size_t>(-1)));
    out = json::array();
    json::array_t& entries = out.get_ref<json::array_t&>();
    read_entries(']', [&] { read_value(entries.emplace_back(), depth); });
    if (pass_) require(pass_->end_array());
  }

  // The entries of an object or an array after its opening bracket, to `close`, comma-separated.
  template <class Entry>
  void read_entries(char close, const Entry& entry) {
    if (next() == close) {
      ++at_;
      return;
    }
    for (;;) {
      entry();
      const char c = next();
      ++at_;
      if (c == close) return;
      if (c != ',') throw Declined{};
    }
  }

  // A string at its opening quote: printable ASCII up to the closing quote, no escape.
  std::string read_string() {
    const std::size_t begin = ++at_;
    for (; at_ < text_.size(); ++at_) {
      const auto c = static_cast<unsigned char>(text_[at_]);
      if (c == '"') return std::string(text_.substr(begin, at_++ - begin));
      if (c < 0x20 || c >= 0x7f || c == '\\') throw Declined{};
    }
    throw Declined{};
  }

  std::size_t digits() {
    const std::size_t begin = at_;
    while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
    return at_ - begin;
  }

  // RFC 8259's number: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
  void read_number(json& out) {
    const std::size_t begin = at_;
    const bool negative = text_[at_] == '-';
    if (negative) ++at_;
    const std::size_t whole = at_;
    const std::size_t integer_digits = digits();
    if (integer_digits == 0 || (integer_digits > 1 && text_[whole] == '0')) throw Declined{};
    bool integer = true;
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      if (digits() == 0) throw Declined{};
      integer = false;
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
      if (digits() == 0) throw Declined{};
      integer = false;
    }
    const char* first = text_.data() + begin;
    const char* last = text_.data() + at_;
    if (integer) {
      // 18 digits always fit an int64; a longer one the passes read (as a double if it overflows).
      if (integer_digits > 18) throw Declined{};
      std::int64_t value = 0;
      std::from_chars(first, last, value);
      if (negative) {
        if (pass_) require(pass_->number_integer(value));
        out = value;
      } else {
        const auto u = static_cast<std::uint64_t>(value);
        if (pass_) require(pass_->number_unsigned(u));
        out = u;
      }
      return;
    }
    double value = 0;
    // from_chars rounds to nearest as strtod does; out of range (1e400, 1e-400) is declined.
    if (const auto result = std::from_chars(first, last, value); result.ec != std::errc() || result.ptr != last)
      throw Declined{};
    if (!std::isfinite(value)) throw Declined{};
    if (pass_) require(pass_->number_float(value, scratch_));
    out = value;
  }

  std::string_view text_;
  std::size_t at_ = 0;
  json::json_sax_t* pass_;
  std::string scratch_;  // the float text given to the first pass: empty
};

}  // namespace

std::optional<json> read_plain_json(std::string_view text, json::json_sax_t* first_pass) {
  try {
    return PlainReader(text, first_pass).read();
  } catch (const Declined&) {
    return std::nullopt;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace regrasp
