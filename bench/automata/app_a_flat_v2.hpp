#pragma once
// The implementation of App. A before the third round of issue 19 (bench/automata/
// app_a_flat_v2.cpp), the third baseline of bench_automata.
#include <memory>

#include "automata/universal.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata::flat_v2 {

// Layout, conditions 1-2 and steps 1-4 as app-a-linear times them: the layout rebuilt into the
// memory of the previous run. True iff conditions 1-2 hold and the machine is universal from 0.
class AppendixA {
 public:
  AppendixA();
  ~AppendixA();
  bool run(const Machine& machine, const Involution& involution);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footlab::automata::flat_v2
