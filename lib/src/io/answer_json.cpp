#include "regrasp/io/answer_json.hpp"

#include <algorithm>
#include <limits>

#include "regrasp/io/json_sink.hpp"

#include "regrasp/model/feasibility.hpp"
#include "regrasp/model/rational.hpp"

namespace regrasp {

using nlohmann::json;

namespace {

// A state with more than four wrenches (docs/model.md §3): every finger's number of contacts, and
// the separating pair when there is one; nothing for four wrenches.
void write_contact_wrenches(JsonSink& out, const ContactWrenches& w) {
  if (!w.many()) return;
  out.field("contacts", w.contacts);
  if (w.separating_pair[0] >= 0) out.field("separating_pair", w.separating_pair);
}

// A value written by `write` as a JSON value.
template <class Write>
json value_of(const Write& write) {
  JsonValueSink sink;
  write(sink);
  return sink.take();
}

}  // namespace

void write_witness(JsonSink& out, const Witness& w) {
  out.begin_object();
  out.field("stage", w.stage);
  out.field("t", w.t);
  out.field("t_exact",
            w.sample ? std::to_string((*w.sample)[0]) + "/" + std::to_string((*w.sample)[1]) : to_string(w.t_exact));
  out.field("reason", to_string(w.reason));
  if (w.reason != FailureReason::form_closure)
    out.field("fingers", w.fingers);
  else if (!w.wrenches.many())
    out.field("cofactor", w.cofactor);
  write_contact_wrenches(out, w.wrenches);
  if (w.order) out.field("order", *w.order);
  if (!w.enclosure.empty()) {
    out.field("enclosure", w.enclosure.text());
    out.field("precision", w.precision);
  }
  if (w.sign_change) {
    out.key("sign_change");
    out.begin_object();
    out.field("t_exact", to_string(w.sign_change->t_exact));
    out.field("sign", w.sign_change->sign);
    out.field("enclosure", w.sign_change->enclosure.text());
    out.field("precision", w.sign_change->precision);
    out.end_object();
  }
  if (w.root_of) {
    out.key("root_of");
    out.begin_object();
    out.key("polynomial");
    out.begin_array();
    for (const Rational& c : w.root_of->polynomial) out.string(to_string(c));
    out.end_array();
    out.key("interval");
    out.begin_array();
    out.string(to_string(w.root_of->lo));
    out.string(to_string(w.root_of->hi));
    out.end_array();
    out.end_object();
  }
  out.end_object();
}

json witness_to_json(const Witness& w) {
  return value_of([&](JsonSink& out) { write_witness(out, w); });
}

void write_certificate(JsonSink& out, const Certificate& c) {
  out.begin_object();
  out.key("stages");
  out.begin_array();
  for (const CertifiedStage& s : c.stages) {
    out.begin_object();
    out.field("stage", s.stage);
    out.field("cofactor_sign", s.cofactor_sign);
    out.field("distances", "above 2r");
    out.field("precision", s.precision);
    out.key("ranges");
    out.begin_array();
    const auto range = [&](const std::string& lo, const std::string& hi) {
      out.begin_array();
      out.string(lo);
      out.string(hi);
      out.end_array();
    };
    if (!s.exact_ranges.empty())
      for (const auto& r : s.exact_ranges) range(to_string(r[0]), to_string(r[1]));
    else
      for (const auto& r : s.ranges) range(to_string(Rational(r[0])), to_string(Rational(r[1])));
    out.end_array();
    if (s.across_notch) out.field("across_notch", true);
    out.end_object();
  }
  out.end_array();
  if (c.order) out.field("order", *c.order);
  out.end_object();
}

json certificate_to_json(const Certificate& c) {
  return value_of([&](JsonSink& out) { write_certificate(out, c); });
}

std::string condition_text(Condition c) {
  if (is_cofactor(c)) return "cofactor " + std::to_string(cofactor_of(c));
  const auto pair = fingers_of(c);
  return "fingers " + std::to_string(pair[0]) + "," + std::to_string(pair[1]);
}

void write_degeneracy(JsonSink& out, const Degeneracy& d) {
  out.begin_object();
  out.field("stage", d.stage);
  out.key("t_range");
  out.begin_array();
  out.string(to_string(d.t0));
  out.string(to_string(d.t1));
  out.end_array();
  out.field("condition", d.condition            ? condition_text(*d.condition)
                         : d.all_cofactors_flip ? "all four cofactors change sign at one instant"
                         : d.at_notch           ? "form closure where a finger may be at a notch"
                                                : "");
  out.field("precision", d.precision);
  out.field("enclosure", d.enclosure.text());
  if (d.order) out.field("order", *d.order);
  out.key("zero_nearby");
  if (d.nearby_finger < 0) {
    out.null();
  } else {
    out.begin_object();
    out.field("finger", d.nearby_finger);
    out.field("within", "2^-" + std::to_string(d.nearby_bits));
    out.end_object();
  }
  out.end_object();
}

json degeneracy_to_json(const Degeneracy& d) {
  return value_of([&](JsonSink& out) { write_degeneracy(out, d); });
}

namespace {

// The certified backend's extra fields, the same for every kind of regrasp answer.
template <class Answer>
void write_proof_fields(JsonSink& out, const Answer& a) {
  if (a.witness) {
    out.key("witness");
    write_witness(out, *a.witness);
  }
  if (a.certificate) {
    out.key("certificate");
    write_certificate(out, *a.certificate);
  }
  if (a.degeneracy) {
    out.key("degenerate");
    write_degeneracy(out, *a.degeneracy);
  }
}

}  // namespace

void write_proof(JsonSink& out, const RegraspAnswer& a) { write_proof_fields(out, a); }
void write_proof(JsonSink& out, const SequentialAnswer& a) { write_proof_fields(out, a); }

void add_proof_to_json(json& out, const RegraspAnswer& a) {
  JsonValueSink sink(out);
  write_proof(sink, a);
}
void add_proof_to_json(json& out, const SequentialAnswer& a) {
  JsonValueSink sink(out);
  write_proof(sink, a);
}

void write_grasp_answer(JsonSink& out, const GraspAnswer& a) {
  out.field("verdict", to_string(a.verdict));
  out.key("form_closure");
  if (a.form_closure_decided)
    out.boolean(a.form_closure);
  else
    out.null();
  out.key("feasible");
  if (a.feasible_decided)
    out.boolean(a.feasible);
  else
    out.null();
  if (a.degeneracy) {
    out.key("degenerate");
    write_degeneracy(out, *a.degeneracy);
  }
  if (a.failing_cofactor >= 0) out.field("failing_cofactor", a.failing_cofactor);
  if (a.overlapping_pair >= 0) out.field("overlapping_fingers", kFingerPairs[a.overlapping_pair]);
  write_contact_wrenches(out, a.wrenches);
}

void add_grasp_answer_to_json(json& out, const GraspAnswer& a) {
  JsonValueSink sink(out);
  write_grasp_answer(sink, a);
}

std::string unsettled_text(const ContinuousExtent& e) {
  switch (e.why) {
    case Unsettled::evaluations:
      return "more than " + std::to_string(e.limit) + " clearance evaluations";
    case Unsettled::pair_evaluations:
      return "more than " + std::to_string(e.limit) + " clearance evaluations of one part against one target";
    case Unsettled::tangency:
      return "a part comes closer to a target than the enclosures can tell (a tangency?)";
    case Unsettled::touch_at_start:
      return "the body touches a target at t = 0 to within the enclosures";
    case Unsettled::none:
      break;
  }
  return "";
}

void add_motion_answer_to_json(json& out, const MotionClearance& m, const MotionCertificate* certificate) {
  if (m.clearance == Clearance::collides) {
    json w{{"t", m.t}, {"reason", "collision"}, {"part", m.answer.part < 0 ? "polygon" : "finger"}};
    if (m.answer.part >= 0) w["finger"] = m.answer.part;
    w["obstacle"] = m.answer.obstacle < 0 ? json("bounds") : json(m.answer.obstacle);
    if (m.stage >= 0) w["stage"] = m.stage, w["stage_t"] = m.stage_t;
    if (m.continuous)
      w["first_contact"] = {m.continuous->free_until, m.t};
    else
      w["sample"] = m.at;
    if (m.t_exact) w["t_exact"] = to_string(*m.t_exact);
    out["witness"] = w;
  } else if (m.clearance == Clearance::undecided) {
    const json d = m.continuous ? json{{"open", {m.continuous->open_from, m.continuous->open_to}},
                                       {"reason", unsettled_text(*m.continuous)}}
                                : json{{"sample", m.at}, {"t", m.t}, {"reason", "a sample could not be decided"}};
    out["degenerate"] = d;
  } else if (m.continuous && certificate) {
    json clearances = json::array();
    // The least clearance or gap shown (a swept pair shown apart without a bound adds none; 0
    // when none is).
    double least = std::numeric_limits<double>::infinity();
    for (const ClearanceCheck& c : certificate->checks) {
      least = std::min(least, c.clearance);
      clearances.push_back({c.t, c.until, c.target, c.part, c.clearance, c.speed});
    }
    for (const SweptCheck& c : certificate->swept)
      if (c.gap > 0) least = std::min(least, c.gap);
    // A separation's gap along n, over |n|, bounds the distance too (rounded down a little).
    for (const SeparationCheck& c : certificate->separations)
      least = std::min(least, c.gap / std::hypot(c.n[0], c.n[1]) * (1 - 0x1p-40));
    if (least == std::numeric_limits<double>::infinity()) least = 0;
    out["certificate"] = {
        {"checks", certificate->checks.size()}, {"least_clearance", least}, {"clearances", clearances}};
    if (!certificate->swept.empty()) {
      json swept = json::array();
      for (const SweptCheck& c : certificate->swept) swept.push_back({c.t, c.until, c.target, c.part, c.gap});
      out["certificate"]["swept"] = swept;
    }
    if (certificate->out_of_reach > 0) {
      out["certificate"]["reach"] = certificate->reach;
      out["certificate"]["out_of_reach"] = certificate->out_of_reach;
    }
    if (!certificate->separations.empty()) {
      json separations = json::array();
      for (const SeparationCheck& c : certificate->separations)
        separations.push_back({c.t, c.until, c.target, c.part, c.gap, c.speed, c.n[0], c.n[1]});
      out["certificate"]["separations"] = separations;
    }
  }
}

json quality_to_json(const GraspQuality& q) {
  return {{"epsilon", q.epsilon.value()},
          {"lower", q.epsilon.lower},
          {"upper", q.epsilon.upper},
          {"precision", q.precision}};
}

json quality_to_json(const MotionQuality& q) {
  return {{"epsilon_min", q.least.value()},
          {"lower", q.least.lower},
          {"upper", q.least.upper},
          {"stage", q.stage},
          {"t", q.t},
          {"t_exact", to_string(q.t_exact)},
          {"form_closure_lost", q.form_closure_lost},
          {"converged", q.converged},
          {"enclosures", q.enclosures}};
}

}  // namespace regrasp
