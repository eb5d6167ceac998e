// The compliance law's prediction of a hand's press and hold (README, "A hand on the arm").
//
// The law moves the joints by P dq, with P the projector of the levels above it, and dq obeys the
// law driven by the estimate of tau_ext = j f, with j = Jc^T u the contact's joint-space direction
// (Jc the touched point's Jacobian, u the hand's direction). Driven along j, dq stays along j
// when Md, Cd and Kd are the same on every joint: dq = j xi, and the touched point moves along u
// by x = j^T P j xi = kappa xi. With the hand's one-sided spring f = max(0, k (h - kappa xi)) (the
// arm may leave the hand) and the momentum observer's first-order lag, the hold is
// one-dimensional:
//   Voigt:   Md xi'' + Cd xi' + Kd xi = f_hat,
//   Maxwell: Md xi'' + (Kd Md / Cd) xi' + Kd xi = f_hat + (Kd / Cd) int f_hat dt,
//   f_hat' = K_obs (f - f_hat),
// the hand seen in the joints as the stiffness kappa k. Integrated along the hand's scripted
// path (approach at its speed until its force, hold, as sim/plant/hands.h moves it), it gives the
// figures a run measures: the decay's 1/e time, the force at the end of the hold, the returns.
#pragma once

#include <optional>

#include "controller/tasks.h"
#include "sim/plant/hands.h"

namespace sim {

// The prediction for a press (none for an impact, or for a law whose coefficients differ between
// joints: the reduction needs them equal). kappa: j^T P j at the hand's start, m^2.
std::optional<PredictedHold> PredictHold(const HandSpec& hand, double kappa,
                                         const controller::ComplianceParams& law,
                                         double observer_gain_per_s, double end_s);

}  // namespace sim
