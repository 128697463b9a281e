#pragma once
// Runs the footlab binary under `mpirun --oversubscribe -np N` and returns its exit code;
// `environment` ("NAME=value ...") is set for the launch.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace footlab::testing {

inline int mpirun(int ranks, const std::string& arguments, const std::string& environment = "") {
  // CI runs as root; OpenMPI refuses that unless told twice.
  const std::string command = environment + " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np " +
                              std::to_string(ranks) + " " + FOOTLAB_CLI + " " + arguments + " >/dev/null 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace footlab::testing
