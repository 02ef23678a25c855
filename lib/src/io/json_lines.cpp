#include "regrasp/io/json_lines.hpp"

#include <new>
#include <vector>

#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/memory_reserve.hpp"

namespace regrasp {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxListEntries = 1000000;
// A line longer than this does not leave its query's value for the next line to reuse.
constexpr std::size_t kKeptLineBytes = 4096;

// The shape a query may have, checked over the text before any of it is parsed (a first pass):
// arrays of at most 8 entries and objects of at most 32 fields, but for the lists that can be
// long — a polygon's vertices, and anything under "environment". A line of 100 MB of numbers in
// another place is refused here, costing nothing, where parsing it would take 18 bytes a byte.
class QueryShape : public ShapePass {
 public:
  explicit QueryShape(std::string where) : where_(std::move(where)) {}
  void restart() override {
    field_.clear();
    levels_.clear();
  }
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    levels_.push_back({false, long_inside(), 0});
    return true;
  }
  bool key(json::string_t& k) override {
    Level& top = levels_.back();
    if (++top.count > 32) fail("an object of more than 32 fields");
    if (levels_.size() == 1) field_ = k;
    top.key = k;
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    const bool vertices = levels_.size() == 1
                              ? field_ == "polygon"
                              : levels_.size() == 2 && field_ == "polygon" && levels_.back().key == "vertices";
    levels_.push_back({true, long_inside() || vertices, 0});
    return true;
  }
  bool end_array() override {
    levels_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Level {
    bool array;
    bool long_allowed;  // a list that may be long (its entries are bounded as usual)
    std::size_t count;
    std::string key = {};
  };
  bool long_inside() const { return field_ == "environment" && !levels_.empty(); }
  // One more entry in the enclosing array.
  bool value() {
    if (levels_.empty() || !levels_.back().array) return true;
    const std::size_t count = ++levels_.back().count;
    if (count > 8 && !levels_.back().long_allowed) fail("an array of more than 8 entries");
    // A long list is bounded too: destroying a parsed value takes room in proportion to its
    // longest list, which the memory reserve must hold after a failure (memory_reserve.hpp).
    if (count > kMaxListEntries) fail("a list of more than 10^6 entries");
    return true;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + ": " + (field_.empty() ? std::string("the query") : field_) + ": " + what);
  }
  std::string where_, field_;
  std::vector<Level> levels_;
};

}  // namespace

LineAnswer line_error(std::int64_t number, const std::string& message) {
  const json out{{"id", nullptr}, {"error", "line " + std::to_string(number) + ": " + message}};
  return LineAnswer{out.dump(-1, ' ', false, json::error_handler_t::replace), true};
}

LineAnswer answer_json_line(std::string_view line, std::int64_t number, const SinkResponder& respond) {
  const std::string where = "line " + std::to_string(number);
  // The line's id, taken as soon as the line is read: out of memory drops the query but not it.
  json id;
  auto failed = [&](const std::string& message) {
    const json out{{"id", id}, {"error", where + ": " + message}};
    return LineAnswer{out.dump(-1, ' ', false, json::error_handler_t::replace), true};
  };
  // The query read into the value of the thread's line before, its storage reused: like lines
  // allocate next to nothing. A long line's value is dropped after it (not kept for the next).
  thread_local json query;
  struct DropLong {
    std::size_t size;
    ~DropLong() {
      if (size > kKeptLineBytes) query = json();
    }
  } drop_long{line.size()};
  try {
    QueryShape shape(where);
    parse_json_into(line, where, query, &shape);
    if (query.is_object() && query.contains("id") && query["id"].is_string()) id = query["id"];
    // One writer a thread, its buffers kept from line to line; started afresh on every line (a
    // line that failed may have left it half-written).
    thread_local JsonText text;
    text.clear();
    respond(query, text);
    return LineAnswer{text.take(), false};
  } catch (const InputError& e) {
    // parse_json's messages name the line already.
    const std::string message = e.what();
    return failed(message.rfind(where + ": ", 0) == 0 ? message.substr(where.size() + 2) : message);
  } catch (const json::exception& e) {
    return failed(std::string("malformed query: ") + printable(e.what()));
  } catch (const std::bad_alloc&) {
    // The query is unwound and freed: the reserve for the next failure's unwinding comes back.
    query = json();
    restore_memory_reserve();
    LineAnswer answer = failed("out of memory answering this line");
    answer.out_of_memory = true;
    return answer;
  } catch (const std::exception& e) {
    return failed(std::string("internal error: ") + printable(e.what()));
  }
}

LineAnswer answer_json_line(std::string_view line, std::int64_t number, const QueryResponder& respond) {
  return answer_json_line(line, number, [&](const json& query, JsonSink& out) { out.value(respond(query)); });
}

}  // namespace regrasp
