#pragma once
// Figures like the paper's, from closed forms only (no physics layer): for the demo program, the
// tests that look at real figures, and the benchmarks.
#include "plot/figure.hpp"

namespace toptrace::plot::samples {

// Like Fig. "PotE": U_eff(θ) = γ/(1 + cos θ) + b cos θ (an18) for several spin rates n
// (γ ∝ n²), minima marked, the energy level of each top drawn between its turning points.
Figure effective_potential();

// Like Fig. "frequency": α(γ) = A/γ + C k3 γ (an33), (a) a low top (C < 0: α crosses zero at
// γ_crit), (b) a high top (C > 0: minimum α(γ_crit) at γ_crit); both branches, the asymptote
// γ = 0 dashed.
Figure frequency();

// The five cases A–E of α(γ) in a 3 × 2 grid.
Figure frequency_cases();

// A video inset: θ(t), φ̇(t), ψ̇(t) and |ΔE|/E (log) as four stacked strips over t ∈ [0, 10] s,
// sized in points for a 420 × 200 px image at one pixel per point.
Figure strip_chart();

}  // namespace toptrace::plot::samples
