#pragma once
// The warnings of a hyperparameter fit to a log, one text for `ehagp fit-gp`
// (stderr) and ehagp.fit_gp (warnings.warn): the fit explains little
// (sigma_eps >= sigma_f of eq. 14's kernel), and, for a zero prior mean whose
// labels follow u[k-1], the advice of the held-input prior mean.

#include <string>

#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/io/log_table.hpp"

namespace ehagp {

// How each front end names what the advice points to.
struct FitAdviceWords {
  std::string check;               // appended to the first warning, e.g. " (try --check)"; may be empty
  std::string held_input_fit;      // e.g. "--prior-mean held-input"
  std::string held_input_run;      // e.g. "--set gp.prior_mean=held-input"
};

struct FitWarnings {
  std::string explains_little;    // empty when noise_std < signal_std
  std::string held_input_advice;  // empty unless explains_little, the prior mean is zero and u[k-1] explains >= 50 %
};

// held: the fit's targets had the held-input prior mean taken off.
FitWarnings fit_warnings(const GpHyperparameters& fitted, const LoggedGpPairs& pairs, bool held,
                         const FitAdviceWords& words);

}  // namespace ehagp
