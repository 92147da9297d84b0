#include "ehagp/gp/gp_hyperparameters.hpp"

#include <stdexcept>
#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/validate.hpp"

namespace ehagp {

void GpHyperparameters::validate(std::size_t input_dim, std::string_view section) const {
  const auto key = [section](const std::string& name) { return std::string(section) + "." + name; };
  if (input_dim == 0) throw FieldError("input_dim", "0", ">= 1");
  require_non_negative(key("noise_std"), noise_std);
  require_positive(key("signal_std"), signal_std);
  if (lengthscales.size() != 1 && lengthscales.size() != input_dim) {
    const std::string allowed = "1 (isotropic) or input_dim = " + std::to_string(input_dim) + " (ARD)";
    throw FieldError(key("lengthscales"), std::to_string(lengthscales.size()) + " entries", allowed,
                     key("lengthscales") + " has " + std::to_string(lengthscales.size()) + " entries: it must have " +
                         allowed);
  }
  for (std::size_t d = 0; d < lengthscales.size(); ++d) {
    require_positive(key("lengthscales[" + std::to_string(d) + "]"), lengthscales[d]);
  }
}

}  // namespace ehagp
