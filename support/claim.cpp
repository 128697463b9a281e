#include "support/claim.hpp"

#include "support/error.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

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

void for_each_item(const ClaimContext& ctx, const std::string& label, std::size_t count,
                   const std::function<void(std::size_t)>& body) {
  Progress progress(label, count, ctx.progress);
  parallel_for(count, ctx.jobs, [&](std::size_t i) {
    body(i);
    progress.advance();
  });
  progress.finish();
}

}  // namespace footlab::support
