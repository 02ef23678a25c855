// What the studies' raw files share (private to lib/experiments): field readers that name where
// they are and accept only what the writers write, and the merge of shards' units.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "regrasp/experiments/sampling_study.hpp"
#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::experiments {
namespace raw {

using nlohmann::json;

inline const json& field(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object");
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(where + (where.empty() ? "" : ": ") + "missing field \"" + key + "\"");
  return *it;
}

inline std::string named(const std::string& where, const std::string& name) {
  return where.empty() ? name : where + "." + name;
}

// A whole number ≥ 0 (a fraction, a negative number or a text is an error).
inline std::int64_t count(const json& j, const std::string& what) {
  if (!j.is_number_integer()) throw InputError(what + ": expected a whole number, got " + printable(j.dump()));
  if (j.is_number_unsigned() &&
      j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throw InputError(what + ": " + j.dump() + " is too large");
  const auto v = j.get<std::int64_t>();
  if (v < 0) throw InputError(what + ": " + std::to_string(v) + " is negative");
  return v;
}

inline int small_count(const json& j, const std::string& what) {
  const std::int64_t v = count(j, what);
  if (v > std::numeric_limits<int>::max()) throw InputError(what + ": " + std::to_string(v) + " is too large");
  return static_cast<int>(v);
}

// A finite number ≥ 0.
inline double measure(const json& j, const std::string& what) {
  if (!j.is_number()) throw InputError(what + ": expected a number, got " + printable(j.dump()));
  const double v = j.get<double>();
  if (!(std::isfinite(v) && v >= 0)) throw InputError(what + ": " + j.dump() + " is not a finite number ≥ 0");
  return v;
}

inline const json& array_of(const json& j, std::size_t size, const std::string& what) {
  if (!j.is_array()) throw InputError(what + ": expected an array");
  if (j.size() != size)
    throw InputError(what + ": expected " + std::to_string(size) + " entries (as the header says), got " +
                     std::to_string(j.size()));
  return j;
}

inline std::string text(const json& j, const std::string& what) {
  if (!j.is_string()) throw InputError(what + ": expected a string");
  return j.get<std::string>();
}

// `a ≤ b`, or an error naming both.
inline void at_most(std::int64_t a, const std::string& what, std::int64_t b, const std::string& bound) {
  if (a > b)
    throw InputError(what + ": " + std::to_string(a) + " is more than " + bound + " (" + std::to_string(b) + ")");
}

template <class T>
void distinct(const std::vector<T>& values, const std::string& what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (values[i] == values[k])
        throw InputError(what + ": the value at " + std::to_string(i + 1) + " repeats the one at " +
                         std::to_string(k + 1));
}

// Reads a raw file: `header(j)` for its first line, `unit(j)` for each further one (blank lines
// skipped). Any error becomes an InputError naming the file and line.
template <class Header, class Unit>
void read_raw_lines(const std::string& content, const std::string& file, const char* kind, Header&& header,
                    Unit&& unit) {
  std::size_t start = 0;
  int number = 0;
  bool seen_header = false;
  try {
    while (start < content.size()) {
      const std::size_t end = std::min(content.find('\n', start), content.size());
      const std::string line = content.substr(start, end - start);
      start = end + 1;
      ++number;
      if (line.empty()) continue;
      const json j = parse_json(line, "");
      if (!seen_header) {
        if (number != 1) throw InputError("the header must be the first line");
        header(j);
        seen_header = true;
      } else {
        unit(j);
      }
    }
  } catch (const std::exception& e) {  // InputError, a JSON type error, a malformed shard text
    std::string message = printable(e.what());
    if (message.rfind(": ", 0) == 0) message = message.substr(2);  // parse_json's, named by us
    throw InputError(file + " line " + std::to_string(number) + ": " + message);
  }
  if (!seen_header) throw InputError(file + ": empty, not a " + kind + " file");
}

// A raw file's header beside its spec, into `file` (which has header and shard): the header
// less its shard (what the shards of one study share), the shard, and the unit count, which must
// be `made`, the count the spec makes.
template <class Raw>
void read_raw_header(Raw& file, const nlohmann::json& j, std::int64_t made) {
  file.header = j;
  file.header.erase("shard");
  file.shard = parse_shard(raw::text(raw::field(j, "shard", ""), "shard"));
  const std::int64_t units = raw::count(raw::field(j, "units", ""), "units");
  if (units != made)
    throw InputError("units: " + std::to_string(units) + ", but the spec makes " + std::to_string(made));
}

// The units of all N shards of one study (each given once, headers equal, every unit of the
// `total` present once and in its own shard), in unit order. `Raw` has header, shard and units;
// a unit has `unit`. Units are kept by number as the files hold them: a header's count alone
// allocates nothing.
template <class Raw>
auto merge_shard_units(std::vector<Raw>& shards, std::size_t total) {
  using Unit = typename decltype(Raw::units)::value_type;
  const Raw& first = shards.front();
  auto name = [](const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); };
  std::set<int> seen_shards;
  std::map<std::int64_t, Unit> units;
  for (auto& s : shards) {
    if (s.header != first.header)
      throw InputError("merge: shard " + name(s.shard) +
                       " comes from a different study (its settings differ from shard " + name(first.shard) + "'s)");
    if (s.shard.count != first.shard.count)
      throw InputError("merge: shards of " + std::to_string(first.shard.count) + " and of " +
                       std::to_string(s.shard.count) + " parts cannot be mixed");
    if (!seen_shards.insert(s.shard.index).second)
      throw InputError("merge: shard " + name(s.shard) + " is given twice");
    for (auto& u : s.units) {
      if (u.unit < 0 || static_cast<std::size_t>(u.unit) >= total || !s.shard.contains(u.unit))
        throw InputError("merge: unit " + std::to_string(u.unit) + " does not belong to shard " + name(s.shard));
      const std::int64_t number = u.unit;
      if (!units.emplace(number, std::move(u)).second)
        throw InputError("merge: unit " + std::to_string(number) + " appears twice");
    }
  }
  for (int k = 1; k <= first.shard.count; ++k)
    if (!seen_shards.count(k))
      throw InputError("merge: shard " + std::to_string(k) + "/" + std::to_string(first.shard.count) + " is missing");
  std::vector<Unit> out;
  std::int64_t expected = 0;
  for (auto& [number, unit] : units) {
    if (number != expected) break;
    out.push_back(std::move(unit));
    ++expected;
  }
  if (out.size() != total)
    throw InputError("merge: unit " + std::to_string(expected) + " is missing (an unfinished shard?)");
  return out;
}

}  // namespace raw
}  // namespace regrasp::experiments
