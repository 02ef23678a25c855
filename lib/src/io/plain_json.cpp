#include "regrasp/io/plain_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <string>
#include <vector>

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

  void read(json& value) {
    read_value(value, 0);
    skip_space();
    if (at_ != text_.size()) throw Declined{};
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

  // Each value is read into `out` where it is of the same kind already (a string's, an array's
  // or an object's storage kept), else `out` is replaced.
  void read_value(json& out, int depth) {
    switch (next()) {
      case '{':
        return read_object(out, depth + 1);
      case '[':
        return read_array(out, depth + 1);
      case '"': {
        const std::string_view text = read_string();
        if (out.is_string())
          out.get_ref<std::string&>().assign(text);
        else
          out = std::string(text);
        if (pass_) require(pass_->string(out.get_ref<std::string&>()));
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

  // The fields read into the object's own (kept where the key is met again, added where new,
  // the rest dropped at its end): objects of a few fields, as queries are, checked for a key
  // twice among those met; a larger one is read afresh.
  void read_object(json& out, int depth) {
    if (depth > kMaxJsonDepth) throw Declined{};
    ++at_;
    if (pass_) require(pass_->start_object(static_cast<std::size_t>(-1)));
    if (!out.is_object() || out.size() > kKeptFields) out = json::object();
    json::object_t& fields = out.get_ref<json::object_t&>();
    const std::size_t first = met_.size();
    read_entries('}', [&] {
      if (next() != '"') throw Declined{};
      const std::string_view name = read_string();
      key_ = name;
      if (pass_) require(pass_->key(key_));
      expect(':');
      auto field = fields.find(name);
      if (field == fields.end())
        field = fields.emplace(std::string(name), json()).first;
      else if (std::find(met_.begin() + static_cast<std::ptrdiff_t>(first), met_.end(), field) != met_.end())
        throw Declined{};  // a key twice: the passes name it
      met_.push_back(field);
      read_value(field->second, depth);
    });
    if (met_.size() - first != fields.size()) {
      for (auto field = fields.begin(); field != fields.end();) {
        if (std::find(met_.begin() + static_cast<std::ptrdiff_t>(first), met_.end(), field) == met_.end())
          field = fields.erase(field);
        else
          ++field;
      }
    }
    met_.resize(first);
    if (pass_) require(pass_->end_object());
  }

  void read_array(json& out, int depth) {
    if (depth > kMaxJsonDepth) throw Declined{};
    ++at_;
    if (pass_) require(pass_->start_array(static_cast<std::size_t>(-1)));
    if (!out.is_array()) out = json::array();
    json::array_t& entries = out.get_ref<json::array_t&>();
    std::size_t count = 0;
    read_entries(']', [&] {
      read_value(count < entries.size() ? entries[count] : entries.emplace_back(), depth);
      ++count;
    });
    entries.resize(count);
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
  std::string_view read_string() {
    const std::size_t begin = ++at_;
    for (; at_ < text_.size(); ++at_) {
      const auto c = static_cast<unsigned char>(text_[at_]);
      if (c == '"') return text_.substr(begin, at_++ - begin);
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

  // Objects of more fields than this are read afresh rather than into their own.
  static constexpr std::size_t kKeptFields = 16;
  std::string_view text_;
  std::size_t at_ = 0;
  json::json_sax_t* pass_;
  std::string scratch_;                        // the float text given to the first pass: empty
  std::string key_;                            // a key as the first pass takes it
  std::vector<json::object_t::iterator> met_;  // the fields met in each open object, innermost last
};

}  // namespace

bool read_plain_json_into(std::string_view text, json& value, json::json_sax_t* first_pass) {
  try {
    PlainReader(text, first_pass).read(value);
    return true;
  } catch (const Declined&) {
    return false;
  } catch (const InputError&) {
    return false;
  }
}

std::optional<json> read_plain_json(std::string_view text, json::json_sax_t* first_pass) {
  json value;
  if (!read_plain_json_into(text, value, first_pass)) return std::nullopt;
  return value;
}

}  // namespace regrasp
