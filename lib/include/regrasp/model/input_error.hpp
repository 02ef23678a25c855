// The one exception type for bad input: a message that names what is wrong and where.
#pragma once

#include <stdexcept>
#include <string>

namespace regrasp {

/// Thrown for input that violates docs/model.md §1 (or a file format): the message names the field,
/// vertex or parameter at fault, so that a user can fix it without reading the source.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace regrasp
