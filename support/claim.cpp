#include "support/claim.hpp"

#include <stdexcept>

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

namespace {
Replicas replicas_of(const ClaimContext& ctx) { return ctx.replicas.share ? ctx.replicas : local_replicas(ctx.jobs); }
}  // namespace

ItemDistributor shared_distributor(const ClaimContext& ctx, const std::string& label) {
  const Replicas replicas = replicas_of(ctx);
  return [replicas, label](const std::vector<std::size_t>& todo, const ItemCompute& compute, const ItemAccept& accept) {
    replicas.share(label, todo, compute, accept);
    return true;
  };
}

void share_items(const ClaimContext& ctx, const std::string& label, std::size_t count,
                 const std::function<Json(std::size_t)>& compute,
                 const std::function<void(std::size_t, const Json&)>& accept) {
  const Replicas replicas = replicas_of(ctx);
  std::vector<std::size_t> todo(count);
  for (std::size_t i = 0; i < count; ++i) todo[i] = i;
  // A result travels as 'r' + CBOR, an error as 'e' + its text.
  const ItemCompute encoded = [&](std::size_t i) {
    try {
      const std::vector<std::uint8_t> cbor = Json::to_cbor(compute(i));
      return "r" + std::string(cbor.begin(), cbor.end());
    } catch (const std::exception& e) {
      return "e" + std::string(e.what());
    }
  };
  std::size_t first_failure = count;
  std::string failure;
  Progress progress(label, count, ctx.progress && replicas.root);
  replicas.share(label, todo, encoded, [&](std::size_t i, const std::string& bytes) {
    progress.advance();
    if (bytes.empty() || bytes[0] != 'r') {
      if (i < first_failure) first_failure = i, failure = bytes.empty() ? "no result" : bytes.substr(1);
      return;
    }
    accept(i, Json::from_cbor(bytes.begin() + 1, bytes.end()));
  });
  progress.finish();
  if (first_failure < count) throw std::runtime_error(failure);
}

}  // namespace footlab::support
