#include "python_values.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>
#include <string_view>

#include "regrasp/io/json_input.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace regrasp {
namespace {

// Thrown where a value is not plain; plain_json_of turns it into nullopt.
struct NotPlain {};

std::string utf8(PyObject* text) {
  Py_ssize_t size = 0;
  const char* bytes = PyUnicode_AsUTF8AndSize(text, &size);
  if (!bytes) {
    PyErr_Clear();  // a lone surrogate: the text's \ud800 gets parse_json's message
    throw NotPlain{};
  }
  return std::string(bytes, static_cast<std::size_t>(size));
}

json number_of(PyObject* v) {
  if (PyFloat_CheckExact(v)) {
    const double d = PyFloat_AS_DOUBLE(v);
    if (!std::isfinite(d)) throw NotPlain{};
    return d;
  }
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(v, &overflow);
  if (overflow == 0) {
    // nlohmann reads a non-negative integer as unsigned.
    if (i >= 0) return static_cast<std::uint64_t>(i);
    return static_cast<std::int64_t>(i);
  }
  if (overflow > 0) {
    const unsigned long long u = PyLong_AsUnsignedLongLong(v);
    if (!PyErr_Occurred()) return static_cast<std::uint64_t>(u);
    PyErr_Clear();
  }
  throw NotPlain{};  // beyond 64 bits the text is read as a double, or refused
}

json json_of(PyObject* v, int depth) {
  if (v == Py_None) return nullptr;
  if (v == Py_True) return true;
  if (v == Py_False) return false;
  if (PyFloat_CheckExact(v) || PyLong_CheckExact(v)) return number_of(v);
  if (PyUnicode_CheckExact(v)) return utf8(v);
  if (depth >= kMaxJsonDepth) throw NotPlain{};
  if (PyDict_CheckExact(v)) {
    json out = json::object();
    PyObject *key = nullptr, *item = nullptr;
    for (Py_ssize_t at = 0; PyDict_Next(v, &at, &key, &item);) {
      if (!PyUnicode_CheckExact(key)) throw NotPlain{};  // json.dumps writes 1 as "1"
      out.emplace(utf8(key), json_of(item, depth + 1));
    }
    return out;
  }
  if (PyList_CheckExact(v) || PyTuple_CheckExact(v)) {
    const Py_ssize_t n = PySequence_Fast_GET_SIZE(v);
    PyObject** items = PySequence_Fast_ITEMS(v);
    json out = json::array();
    out.get_ref<json::array_t&>().reserve(static_cast<std::size_t>(n));
    for (Py_ssize_t k = 0; k < n; ++k) out.push_back(json_of(items[k], depth + 1));
    return out;
  }
  throw NotPlain{};
}

}  // namespace

std::optional<json> plain_json_of(py::handle value) {
  try {
    return json_of(value.ptr(), 0);
  } catch (const NotPlain&) {
    return std::nullopt;
  }
}

py::object python_of(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case json::value_t::number_float: {
      const double d = value.get<double>();
      return std::isfinite(d) ? py::object(py::float_(d)) : py::object(py::none());
    }
    case json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list out(value.size());
      for (std::size_t k = 0; k < value.size(); ++k) out[k] = python_of(value[k]);
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (auto it = value.begin(); it != value.end(); ++it) out[py::str(it.key())] = python_of(it.value());
      return out;
    }
    default:
      throw std::logic_error("an answer holds a binary or discarded JSON value");
  }
}

void PythonSink::put(py::object v) {
  if (levels_.empty()) {
    root_ = std::move(v);
    return;
  }
  Level& top = levels_.back();
  if (top.object)
    top.fields.emplace_back(key_, std::move(v));
  else
    top.items.append(std::move(v));
}

void PythonSink::open(bool object) {
  // The key it goes under in its parent, kept while its own keys come.
  std::string under = !levels_.empty() && levels_.back().object ? key_ : std::string();
  Level& level = levels_.emplace_back();
  level.object = object;
  level.key = std::move(under);
}

void PythonSink::begin_object() { open(true); }
void PythonSink::begin_array() { open(false); }

void PythonSink::end_object() {
  if (levels_.empty() || !levels_.back().object) throw std::logic_error("PythonSink: no object to end");
  auto fields = std::move(levels_.back().fields);
  key_ = std::move(levels_.back().key);
  levels_.pop_back();
  // The text's order, nlohmann's: by the keys' bytes.
  std::sort(fields.begin(), fields.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  py::dict out;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0 && fields[k].first == fields[k - 1].first)
      throw std::logic_error("PythonSink: a key twice in one object");
    out[py::str(fields[k].first)] = std::move(fields[k].second);
  }
  put(std::move(out));
}

void PythonSink::end_array() {
  if (levels_.empty() || levels_.back().object) throw std::logic_error("PythonSink: no array to end");
  py::list out = std::move(levels_.back().items);
  key_ = std::move(levels_.back().key);
  levels_.pop_back();
  put(std::move(out));
}

void PythonSink::key(std::string_view name) {
  if (levels_.empty() || !levels_.back().object) throw std::logic_error("PythonSink: a key outside an object");
  key_.assign(name);
}

void PythonSink::string(std::string_view text) { put(py::str(text.data(), text.size())); }
void PythonSink::signed_number(std::int64_t n) { put(py::int_(n)); }
void PythonSink::unsigned_number(std::uint64_t n) { put(py::int_(n)); }
void PythonSink::number(double x) { put(std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none())); }
void PythonSink::boolean(bool b) { put(py::bool_(b)); }
void PythonSink::null() { put(py::none()); }
void PythonSink::value(const json& v) { put(python_of(v)); }

py::object PythonSink::take() {
  if (!levels_.empty()) throw std::logic_error("PythonSink: a value taken before it is complete");
  return std::move(root_);
}

}  // namespace regrasp
