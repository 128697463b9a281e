// The evaluation journal of `feasibility build` (planners/feasibility/journal.hpp): opened as a
// resumed build opens it (4 dimensions, a fixed parameters line), every record replayed against
// the points this "build" asks for, (k, k/2, -k, 1/(k+1)) for record k as in the seed corpus,
// then one evaluation appended.
#include <array>

#include "planners/feasibility/journal.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.journal", [](const std::filesystem::path& path) {
    footlab::planners::feasibility::EvaluationJournal journal(path, 4, R"({"fuzz":"journal"})");
    const auto point = [](std::size_t k) {
      const double x = static_cast<double>(k);
      return std::array<double, 4>{x, x / 2, -x, 1 / (x + 1)};
    };
    double value = 0;
    for (std::size_t k = 0; k < journal.logged(); ++k) journal.replay(point(k).data(), value);
    journal.append(point(journal.logged()).data(), 1);
  });
}
