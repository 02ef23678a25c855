#include "regrasp/io/json_sink.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace regrasp {

namespace {

// A text JSON writes as it is: printable ASCII but the quote and the backslash.
bool plain(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
}

const nlohmann::json::error_handler_t kReplace = nlohmann::json::error_handler_t::replace;

}  // namespace

void JsonText::before_value() {
  if (depth_ == 0) return;
  Level& level = levels_[depth_ - 1];
  if (!level.object && level.count++ > 0) text_ += ',';
}

void JsonText::open(bool object) {
  before_value();
  text_ += object ? '{' : '[';
  if (depth_ == levels_.size()) levels_.emplace_back();
  Level& level = levels_[depth_++];
  level.object = object;
  level.begin = text_.size();
  level.count = 0;
  level.fields.clear();
}

void JsonText::begin_object() { open(true); }
void JsonText::begin_array() { open(false); }

void JsonText::key(std::string_view name) {
  if (depth_ == 0 || !levels_[depth_ - 1].object) throw std::logic_error("JsonText: a key outside an object");
  // The fields are sorted by their keys as written: only keys written as they are sort as
  // nlohmann sorts them (by their bytes).
  if (!plain(name)) throw std::logic_error("JsonText: a key that needs escaping");
  Level& level = levels_[depth_ - 1];
  if (level.count++ > 0) text_ += ',';
  level.fields.push_back({text_.size(), name.size()});
  text_ += '"';
  text_.append(name);
  text_ += "\":";
}

void JsonText::sort_fields(Level& level) {
  const auto key_of = [&](const Field& f) { return std::string_view(text_).substr(f.begin + 1, f.key_size); };
  const auto before = [&](const Field& a, const Field& b) { return key_of(a) < key_of(b); };
  std::vector<Field>& fields = level.fields;
  if (std::is_sorted(fields.begin(), fields.end(), before)) {
    if (std::adjacent_find(fields.begin(), fields.end(),
                           [&](const Field& a, const Field& b) { return key_of(a) == key_of(b); }) != fields.end())
      throw std::logic_error("JsonText: a key twice in one object");
    return;
  }
  // Each field's text ends where the next one written begins (less its comma), the last at the end.
  std::vector<std::pair<Field, std::size_t>> spans;
  spans.reserve(fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k)
    spans.emplace_back(fields[k], k + 1 < fields.size() ? fields[k + 1].begin - 1 : text_.size());
  std::sort(spans.begin(), spans.end(), [&](const auto& a, const auto& b) { return before(a.first, b.first); });
  scratch_.clear();
  for (std::size_t k = 0; k < spans.size(); ++k) {
    if (k > 0 && key_of(spans[k].first) == key_of(spans[k - 1].first))
      throw std::logic_error("JsonText: a key twice in one object");
    if (k > 0) scratch_ += ',';
    scratch_.append(text_, spans[k].first.begin, spans[k].second - spans[k].first.begin);
  }
  text_.resize(level.begin);
  text_ += scratch_;
}

void JsonText::end_object() {
  if (depth_ == 0 || !levels_[depth_ - 1].object) throw std::logic_error("JsonText: no object to end");
  sort_fields(levels_[depth_ - 1]);
  text_ += '}';
  --depth_;
}

void JsonText::end_array() {
  if (depth_ == 0 || levels_[depth_ - 1].object) throw std::logic_error("JsonText: no array to end");
  text_ += ']';
  --depth_;
}

void JsonText::string(std::string_view text) {
  before_value();
  if (plain(text)) {
    text_ += '"';
    text_.append(text);
    text_ += '"';
  } else {
    // Escapes and invalid UTF-8 as nlohmann writes them.
    text_ += nlohmann::json(std::string(text)).dump(-1, ' ', false, kReplace);
  }
}

void JsonText::signed_number(std::int64_t n) {
  before_value();
  char digits[24];
  text_.append(digits, std::to_chars(digits, digits + sizeof digits, n).ptr);
}

void JsonText::unsigned_number(std::uint64_t n) {
  before_value();
  char digits[24];
  text_.append(digits, std::to_chars(digits, digits + sizeof digits, n).ptr);
}

void JsonText::number(double x) {
  before_value();
  if (!std::isfinite(x)) {
    text_ += "null";
    return;
  }
  // nlohmann's own shortest round-trip form (Grisu2, "1.0" for an integral value), the very
  // routine its dump calls: the same digits as a dumped value.
  char digits[64];
  text_.append(digits, nlohmann::detail::to_chars(digits, digits + sizeof digits, x));
}

void JsonText::boolean(bool b) {
  before_value();
  text_ += b ? "true" : "false";
}

void JsonText::null() {
  before_value();
  text_ += "null";
}

void JsonText::value(const nlohmann::json& v) {
  before_value();
  text_ += v.dump(-1, ' ', false, kReplace);
}

std::string JsonText::take() {
  if (depth_ != 0) throw std::logic_error("JsonText: a value taken before it is complete");
  std::string out = text_;
  clear();
  return out;
}

void JsonText::clear() {
  // The buffer is kept for the next value, but not a large one's: an answer of megabytes (a long
  // move's certificate) does not stay with its writer.
  constexpr std::size_t kKeptBytes = std::size_t{1} << 16;
  if (text_.capacity() > kKeptBytes)
    std::string().swap(text_);
  else
    text_.clear();
  depth_ = 0;
}

JsonValueSink::JsonValueSink(nlohmann::json& object) : top_object_(&object) {
  if (!object.is_object()) throw std::logic_error("JsonValueSink: fields go into an object");
  open_.push_back(&object);
}

nlohmann::json& JsonValueSink::slot() {
  if (open_.empty()) return root_;
  nlohmann::json& container = *open_.back();
  if (container.is_array()) return container.emplace_back();
  nlohmann::json::object_t& fields = container.get_ref<nlohmann::json::object_t&>();
  const auto [at, inserted] = fields.emplace(key_, nullptr);
  if (!inserted) throw std::logic_error("JsonValueSink: a key twice in one object");
  return at->second;
}

void JsonValueSink::begin_object() {
  nlohmann::json& s = slot();
  s = nlohmann::json::object();
  open_.push_back(&s);
}

void JsonValueSink::begin_array() {
  nlohmann::json& s = slot();
  s = nlohmann::json::array();
  open_.push_back(&s);
}

void JsonValueSink::end_object() {
  if (open_.empty() || !open_.back()->is_object()) throw std::logic_error("JsonValueSink: no object to end");
  open_.pop_back();
}

void JsonValueSink::end_array() {
  if (open_.empty() || !open_.back()->is_array()) throw std::logic_error("JsonValueSink: no array to end");
  open_.pop_back();
}

void JsonValueSink::key(std::string_view name) {
  if (open_.empty() || !open_.back()->is_object()) throw std::logic_error("JsonValueSink: a key outside an object");
  key_.assign(name);
}

void JsonValueSink::string(std::string_view text) { slot() = std::string(text); }
void JsonValueSink::signed_number(std::int64_t n) { slot() = n; }
void JsonValueSink::unsigned_number(std::uint64_t n) { slot() = n; }
void JsonValueSink::number(double x) { slot() = x; }
void JsonValueSink::boolean(bool b) { slot() = b; }
void JsonValueSink::null() { slot() = nullptr; }
void JsonValueSink::value(const nlohmann::json& v) { slot() = v; }

nlohmann::json JsonValueSink::take() {
  if (top_object_ ? open_.size() != 1 : !open_.empty())
    throw std::logic_error("JsonValueSink: a value taken before it is complete");
  if (top_object_) return *top_object_;
  nlohmann::json out = std::move(root_);
  root_ = nullptr;
  return out;
}

}  // namespace regrasp
