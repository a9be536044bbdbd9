#pragma once
/// @file
/// Default strategy parameters of active (μ/μ_w, λ)-CMA-ES, as pycma 4.4 computes them
/// (Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, with pycma's constants).

#include <algorithm>
#include <cmath>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// Strategy parameters of one CMA-ES run: population size, recombination weights and learning
/// rates. Computed once per run by cmaes_parameters().
///
/// Deliberate choices, all pycma's unless said otherwise:
/// - weights w'_i = ln((λ+1)/2) − ln i; the positive ones sum to 1; the negative ones (active CMA)
///   are scaled to sum to −min(1 + c1/cμ, 1 + 2 μ_eff⁻/(μ_eff + 2), (1 − c1 − cμ)/(n cμ)),
///   so that c1 + cμ Σw = 0 ("zero decay") unless positive definiteness caps it;
/// - c_σ = (μ_eff + 2)/(n + μ_eff + 3) (pycma; the tutorial has + 5);
/// - c_μ = min(1 − c1, 2 (0.25 + μ_eff − 2 + 1/μ_eff)/((n + 2)² + μ_eff)) (pycma's 0.25 offset);
/// - c1 = min(1, λ/6) · 2/((n + 1.3)² + μ_eff);
/// - E‖N(0, I)‖ exact (Gamma-function ratio) up to n = 100, then the asymptotic series
///   √n (1 − 1/(4n) + 1/(32n²)); pycma switches to Hansen's fitted series above n = 6, which
///   differs by less than 1e-4 relative.
template <class Scalar>
struct CmaesParameters {
  int n = 0;                ///< search-space dimension
  int lambda = 0;           ///< population size λ
  int mu = 0;               ///< number of positive weights μ
  VecX<Scalar> weights;     ///< size λ: w_1 ≥ … ≥ w_λ; the first μ positive and summing to 1
  Scalar mu_eff = 0;        ///< variance-effective selection mass of the positive weights
  Scalar mu_eff_minus = 0;  ///< the same for the negative weights (0 when there are none)
  Scalar sum_weights = 0;   ///< Σ_{i=1..λ} w_i (= 1 + Σ negative weights)
  Scalar c_sigma = 0;       ///< cumulation constant of the step-size path
  Scalar d_sigma = 0;       ///< step-size damping
  Scalar c_c = 0;           ///< cumulation constant of the rank-one path
  Scalar c1 = 0;            ///< rank-one learning rate
  Scalar c_mu = 0;          ///< rank-μ learning rate
  Scalar chi_n = 0;         ///< E‖N(0, I_n)‖
  int eigen_gap = 1;        ///< iterations between eigendecompositions (pycma's lazy gap, ≥ 1)
};

/// Default parameters for dimension n.
/// @param n dimension, ≥ 1.
/// @param lambda population size, 0 for the default 4 + ⌊3 ln n⌋, else ≥ 2.
/// @param mu number of parents, 0 for the default ⌊λ/2⌋, else in [1, λ].
/// @param active whether the worst λ − μ candidates get negative weights (active CMA).
/// @throws InvalidArgument naming the argument if one is out of range.
/// Allocation: the weights vector (size λ). Complexity: O(λ).
template <class Scalar>
CmaesParameters<Scalar> cmaes_parameters(int n, int lambda = 0, int mu = 0, bool active = true) {
  TOORAD_CHECK(n >= 1, "cmaes_parameters: n = ", n, ": the dimension must be >= 1");
  TOORAD_CHECK(lambda == 0 || lambda >= 2, "CmaesOptions.lambda = ", lambda,
               ": must be 0 (default 4 + floor(3 ln n)) or >= 2");
  CmaesParameters<Scalar> p;
  p.n = n;
  const double dn = n;
  p.lambda = lambda != 0 ? lambda : 4 + static_cast<int>(std::floor(3.0 * std::log(dn)));
  TOORAD_CHECK(mu >= 0 && mu <= p.lambda, "CmaesOptions.mu = ", mu,
               ": must be 0 (default lambda/2) or in [1, lambda = ", p.lambda, "]");
  p.mu = mu != 0 ? mu : p.lambda / 2;
  const double dlambda = p.lambda;

  // Raw weights ref − ln i. The default μ = ⌊λ/2⌋ uses pycma's ref = ln((λ+1)/2); a user μ uses
  // ref = ln(μ + 1/2), which makes exactly the first μ raw weights positive.
  const double ref = (p.mu == p.lambda / 2) ? std::log((dlambda + 1.0) / 2.0) : std::log(p.mu + 0.5);
  double sum_pos = 0.0, sum_pos_sq = 0.0, sum_neg = 0.0, sum_neg_sq = 0.0;
  VecX<double> w(p.lambda);
  for (int i = 0; i < p.lambda; ++i) {
    w[i] = ref - std::log(i + 1.0);
    if (i < p.mu) {
      w[i] = std::max(w[i], 0.0);
      sum_pos += w[i];
      sum_pos_sq += w[i] * w[i];
    } else {
      w[i] = std::min(w[i], 0.0);
      sum_neg += w[i];
      sum_neg_sq += w[i] * w[i];
    }
  }
  const double mu_eff = sum_pos * sum_pos / sum_pos_sq;
  const double mu_eff_minus = sum_neg_sq > 0.0 ? sum_neg * sum_neg / sum_neg_sq : 0.0;

  const double c_sigma = (mu_eff + 2.0) / (dn + mu_eff + 3.0);
  const double d_sigma = 1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (dn + 1.0)) - 1.0) + c_sigma;
  const double c_c = (4.0 + mu_eff / dn) / (dn + 4.0 + 2.0 * mu_eff / dn);
  const double c1 = std::min(1.0, dlambda / 6.0) * 2.0 / ((dn + 1.3) * (dn + 1.3) + mu_eff);
  const double c_mu =
      std::min(1.0 - c1, 2.0 * (0.25 + mu_eff - 2.0 + 1.0 / mu_eff) / ((dn + 2.0) * (dn + 2.0) + mu_eff));

  double neg_total = 0.0;  // |Σ negative weights| after scaling
  if (active && sum_neg < 0.0) {
    const double alpha_decay = 1.0 + c1 / c_mu;
    const double alpha_mu_eff = 1.0 + 2.0 * mu_eff_minus / (mu_eff + 2.0);
    const double alpha_posdef = (1.0 - c1 - c_mu) / (dn * c_mu);
    neg_total = std::min({alpha_decay, alpha_mu_eff, alpha_posdef});
  }
  p.weights.resize(p.lambda);
  for (int i = 0; i < p.lambda; ++i) {
    const double wi = i < p.mu ? w[i] / sum_pos : (neg_total > 0.0 ? w[i] * neg_total / -sum_neg : 0.0);
    p.weights[i] = static_cast<Scalar>(wi);
  }
  p.mu_eff = static_cast<Scalar>(mu_eff);
  p.mu_eff_minus = static_cast<Scalar>(mu_eff_minus);
  p.sum_weights = static_cast<Scalar>(1.0 - neg_total);
  p.c_sigma = static_cast<Scalar>(c_sigma);
  p.d_sigma = static_cast<Scalar>(d_sigma);
  p.c_c = static_cast<Scalar>(c_c);
  p.c1 = static_cast<Scalar>(c1);
  p.c_mu = static_cast<Scalar>(c_mu);
  if (n <= 100) {
    p.chi_n = static_cast<Scalar>(std::sqrt(2.0) * std::tgamma((dn + 1.0) / 2.0) / std::tgamma(dn / 2.0));
  } else {
    p.chi_n = static_cast<Scalar>(std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (32.0 * dn * dn)));
  }
  const double gap = 1.0 / (c1 + c_mu) / dn / 10.0;
  p.eigen_gap = std::max(1, static_cast<int>(std::floor(gap)));
  return p;
}

}  // namespace toorad
