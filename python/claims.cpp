// footlab.claims: the thesis's claims of the catalogue (experiments/catalog.hpp) and
// `footlab reproduce`, whose claims.json comes back as a dict.
#include <pybind11/stl.h>

#include "experiments/catalog.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/reproduce.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/release.hpp"
#include "support/parallel.hpp"

namespace footlab::python {

void bind_claims(py::module_& m) {
  m.def("list", [] {
          py::list out;
          for (const support::Claim& c : experiments::all_claims()) {
            py::dict d;
            d["id"] = c.id;
            d["reference"] = c.reference;
            d["title"] = c.title;
            d["thesis"] = c.thesis;
            out.append(d);
          }
          return out;
        },
        "The claims of `footlab reproduce --list`: id, reference, title and what the thesis states");

  m.def("reproduce", [](const std::vector<std::string>& only, const std::string& scale, py::handle out, int jobs,
                        std::uint64_t seed, bool progress) {
          experiments::ReproduceOptions options;
          options.scale = support::parse_scale(scale, "--scale");
          options.only = only;
          // Without `out`, a temporary folder, removed once claims.json is read.
          const bool temporary = out.is_none();
          options.out = temporary ? to_path(py::module_::import("tempfile").attr("mkdtemp")("", "footlab-report-"))
                                  : to_path(out);
          options.jobs = jobs;
          options.seed = seed;
          options.progress = progress;
          const auto claims = experiments::select_claims(experiments::all_claims(), only);
          const experiments::ReproduceSummary summary =
              without_gil([&] { return experiments::reproduce(claims, options); });
          py::object report = to_python(experiments::report_json(summary, options));
          if (temporary) std::filesystem::remove_all(options.out);
          return report;
        },
        py::arg("only") = std::vector<std::string>{}, py::kw_only(), py::arg("scale") = "quick", py::arg("out") = py::none(),
        py::arg("jobs") = support::hardware_jobs(), py::arg("seed") = experiments::kDefaultSeed,
        py::arg("progress") = false,
        "Runs the claims `only` (all when empty) as `footlab reproduce`, writing the report into `out`; returns "
        "claims.json's content");
}

}  // namespace footlab::python
