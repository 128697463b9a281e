#include "automata/universal_report.hpp"

#include "support/error.hpp"

namespace footlab::automata {

UniversalReport universal_report(const UniversalQuery& query, const std::string& target_where) {
  const Machine& m = *query.machine;
  UniversalReport report;
  support::Json& doc = report.doc;
  doc["involution_source"] = query.involution ? query.involution_source : "search";
  std::optional<Involution> inv = query.involution;
  if (!inv) inv = search_involution(m).involution;
  const InvolutionCheck check = inv ? check_involution(m, *inv) : InvolutionCheck{};
  if (!check.ok) {
    doc["universal"] = nullptr;
    doc["uturn"] = false;
    doc["reason"] = "Thm 2.2.2 assumes the U-turn property and the machine lacks it: " +
                    (inv ? check.reason : std::string("no involution satisfies conditions 1-2 of Def. 2.2.4"));
    return report;
  }
  const UniversalResult r = decide_universal(m, query.source);
  doc.update(universal_result_to_json(m, r));
  doc["uturn"] = true;
  doc["assumes"] = "condition 3 of Def. 2.2.4 (q ->*_(0,0) q^T); conditions 1-2 checked";
  doc["involution"] = involution_to_json(m, *inv);
  if (query.target) {
    if (!r.universal)
      throw InputError(target_where, "the machine is not universal from " + m.state_name(query.source) + ": " + r.reason);
    UturnPaths uturn(m, *inv);
    report.witness = universal_witness(m, r, uturn, *query.target);
    doc["target"] = configuration_to_json(m, *query.target);
    doc["witness"] = witness_to_json(m, *report.witness);
    doc["witness_expanded_length"] = report.witness->expanded_length().get_str();
    doc["witness_replayed"] = true;
  }
  return report;
}

}  // namespace footlab::automata
