#include "support/claim.hpp"

#include "support/error.hpp"

namespace footlab::support {

std::string to_string(Scale scale) { return scale == Scale::quick ? "quick" : "full"; }

std::string to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::deviates: return "deviates";
    case Verdict::failed: return "failed";
  }
  return "failed";
}

Scale parse_scale(const std::string& text, const std::string& where) {
  if (text == "quick") return Scale::quick;
  if (text == "full") return Scale::full;
  throw InputError(where, "unknown scale '" + text + "' (expected quick or full)");
}

}  // namespace footlab::support
