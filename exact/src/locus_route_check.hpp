// The exact check that a stage between exact contacts on a simple polygon moves its fingers on
// the finger locus Γ as docs/model.md §6 ("on a simple polygon") defines (private to exact/).
// The motion is made in double (FingerTravel::on_locus): its pieces, its way round and its notch
// ends are read from Γ's double construction. The decision may rest on them only once they are
// shown to be the certified Γ's.
#pragma once

#include "problem_geometry.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/model/regrasp_motion.hpp"

namespace regrasp::exact {

/// Every finger of `stage` on the certified Γ (one standing at a notch there in its notch form,
/// as its travel requires); a moving one
/// within one piece of it, or on a route whose legs lie on consecutive certified pieces from the
/// piece of one contact to the other's (a contact exactly at a smooth junction may have its leg
/// on the piece beyond), a junction marked a notch exactly where the certified piece after it
/// starts at one, its ends marked notches exactly where its contacts are, and which is certainly
/// the shorter way round. Throws InputError naming the finger otherwise.
void require_on_locus(const ProblemGeometry& geometry, const Stage& stage, const ExactOptions& options);

}  // namespace regrasp::exact
