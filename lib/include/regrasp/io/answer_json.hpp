// The answers of the checker as JSON: the fields of the oracle's answer lines (docs/cli.md
// "check"), written once for every command that prints a verdict. Each is written into a
// JsonSink (json_sink.hpp: as text for the oracle's lines, as a value for everything else); the
// *_to_json forms give it as a value.
#pragma once

#include <nlohmann/json.hpp>

#include "regrasp/decide/checker.hpp"
#include "regrasp/io/json_sink.hpp"

namespace regrasp {

/// {"stage", "t", "t_exact", "reason", "cofactor" | "fingers", "order"?, "enclosure"?, "precision"?}
void write_witness(JsonSink& out, const Witness& w);
nlohmann::json witness_to_json(const Witness& w);
/// {"stages": [{"stage", "cofactor_sign", "distances", "precision", "ranges"}], "order"?}; range
/// ends as exact "p/q" texts.
void write_certificate(JsonSink& out, const Certificate& c);
nlohmann::json certificate_to_json(const Certificate& c);
/// {"stage", "t_range", "condition", "precision", "enclosure", "order"?, "zero_nearby"}
void write_degeneracy(JsonSink& out, const Degeneracy& d);
nlohmann::json degeneracy_to_json(const Degeneracy& d);
/// Why a continuous decision left a motion undecided, as the answer's "reason" says it.
std::string unsettled_text(const ContinuousExtent& e);
/// "cofactor k" or "fingers i,j".
std::string condition_text(Condition c);

/// The fields "witness", "certificate" and "degenerate" where the answer has them (written into
/// the object being written, or added to `out`).
void write_proof(JsonSink& out, const RegraspAnswer& a);
void write_proof(JsonSink& out, const SequentialAnswer& a);
void add_proof_to_json(nlohmann::json& out, const RegraspAnswer& a);
void add_proof_to_json(nlohmann::json& out, const SequentialAnswer& a);
/// A grasp answer's fields "verdict", "form_closure", "feasible" (null when undecided),
/// "degenerate", "failing_cofactor" and "overlapping_fingers" (the last three where present).
void write_grasp_answer(JsonSink& out, const GraspAnswer& a);
void add_grasp_answer_to_json(nlohmann::json& out, const GraspAnswer& a);

/// A grasp's certified ε (docs/model.md §15): {"epsilon", "lower", "upper", "precision"}, the
/// bounds rounded outward (epsilon their middle).
nlohmann::json quality_to_json(const GraspQuality& q);
/// A regrasp's least ε: {"epsilon_min", "lower", "upper", "stage", "t", "t_exact",
/// "form_closure_lost", "converged", "enclosures"}.
nlohmann::json quality_to_json(const MotionQuality& q);

/// A motion's collision answer (a `move` query, or the collision part of a regrasp among
/// obstacles): a collision's "witness" {"t", "reason": "collision", "part": "polygon" | "finger",
/// "finger"?, "obstacle": k | "bounds", "stage"?, "stage_t"?, and "sample" "k/N" (sampled) or
/// "first_contact" [from, to] (continuous)}; for a continuous free answer a "certificate"
/// {"checks", "least_clearance", "clearances": [[t, until, target, part, clearance, speed], …]};
/// for an undecided one "degenerate" {"open": [from, to], "reason"}.
void add_motion_answer_to_json(nlohmann::json& out, const MotionClearance& m, const MotionCertificate* certificate);

}  // namespace regrasp
