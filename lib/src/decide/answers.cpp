#include "regrasp/decide/answers.hpp"

namespace regrasp {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::valid:
      return "valid";
    case Verdict::invalid:
      return "invalid";
    case Verdict::degenerate:
      return "degenerate";
  }
  return "invalid";
}

std::string_view to_string(Clearance c) {
  switch (c) {
    case Clearance::free:
      return "free";
    case Clearance::collides:
      return "collides";
    case Clearance::undecided:
      return "undecided";
  }
  return "undecided";
}

std::string_view to_string(FailureReason r) {
  return r == FailureReason::form_closure ? "form_closure" : "finger_overlap";
}

Verdict both_hold(Verdict a, Verdict b) {
  // The weaker of the two, in the order invalid < degenerate < valid.
  if (a == Verdict::invalid) return a;
  if (b == Verdict::invalid) return b;
  return a == Verdict::degenerate ? a : b;
}

Order shown_order(const SequentialAnswer& a) {
  if (!a.valid_orders.empty()) return a.valid_orders.front();
  return a.witness && a.witness->order ? *a.witness->order : Order{0, 1, 2, 3};
}

}  // namespace regrasp
