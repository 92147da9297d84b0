#pragma once
// ConfigError and InputError live in common/errors.hpp (below every piece, so that
// record/ can throw them); this header stays for the code that includes it from io.
#include "ehagp/common/errors.hpp"
