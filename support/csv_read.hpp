#pragma once
// Reading the CSV files footlab writes (TRAJ.csv, RUN.csv: plain cells, no quotes), shared by
// the readers of motions (planners/view, planners/simulation).
#include <string>
#include <vector>

namespace footlab::support {

// The cells of one line, split at every comma ("\r" at the end dropped).
std::vector<std::string> split_csv_line(const std::string& line);
// A finite number filling the whole cell; InputError naming `where` otherwise.
double parse_csv_number(const std::string& cell, const std::string& where);

}  // namespace footlab::support
