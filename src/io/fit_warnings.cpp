#include "ehagp/io/fit_warnings.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "ehagp/common/text.hpp"

namespace ehagp {
namespace {

// Share of the labels' variance a straight line in u[k-1] explains (the squared correlation), or NaN.
double held_input_share(const LoggedGpPairs& pairs) {
  double n = 0, sl = 0, su = 0, sll = 0, suu = 0, slu = 0;
  for (Eigen::Index i = 0; i < pairs.labels.size(); ++i) {
    const double l = pairs.labels(i), u = pairs.held_u(i);
    if (!std::isfinite(l) || !std::isfinite(u)) continue;
    n += 1, sl += l, su += u, sll += l * l, suu += u * u, slu += l * u;
  }
  const double vl = sll - sl * sl / n, vu = suu - su * su / n, c = slu - sl * su / n;
  return n > 1 && vl > 0 && vu > 0 ? c * c / (vl * vu) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

FitWarnings fit_warnings(const GpHyperparameters& hp, const LoggedGpPairs& pairs, bool held,
                         const FitAdviceWords& words) {
  FitWarnings w;
  if (hp.noise_std < hp.signal_std) return w;
  const double share = hp.signal_std * hp.signal_std / (hp.signal_std * hp.signal_std + hp.noise_std * hp.noise_std);
  std::ostringstream os;
  os << "the fit explains little: noise_std = " << significant(hp.noise_std, 4)
     << " >= signal_std = " << significant(hp.signal_std, 4) << " (the GP's share of the label variance, "
     << "sigma_f^2 / (sigma_f^2 + sigma_eps^2), is " << fixed(100.0 * share, 1)
     << " %): the GP would mostly average noise, and these values can make tracking worse" << words.check;
  w.explains_little = os.str();
  const double u_share = held_input_share(pairs);
  if (!held && std::isfinite(u_share) && u_share >= 0.5) {
    w.held_input_advice = "the labels are dominated by b_hat u[k-1] (a line in u[k-1] explains " +
                          fixed(100.0 * u_share, 1) + " % of their variance): fit what the input does not explain with " +
                          words.held_input_fit + ", and run with " + words.held_input_run;
  }
  return w;
}

}  // namespace ehagp
