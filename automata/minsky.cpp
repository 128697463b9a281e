#include "automata/minsky.hpp"

#include <unordered_map>

#include "support/error.hpp"

namespace footlab::automata {

namespace {
using Op = MinskyInstruction::Op;
const char* op_name(Op op) {
  switch (op) {
    case Op::inc: return "inc";
    case Op::dec: return "dec";
    case Op::jz: return "jz";
    case Op::halt: return "halt";
  }
  return "?";
}
const char* counter_name(int c) { return c == 0 ? "x" : "y"; }
}  // namespace

bool looks_like_minsky(const support::Json& doc) { return doc.is_object() && doc.contains("instructions"); }

MinskyProgram minsky_from_json(const support::JsonField& root) {
  root.expect_keys({"instructions", "start"});
  const support::JsonField list = root["instructions"];
  const std::size_t n = list.expect_array(1);
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField label = list[i]["label"];
    if (!index.emplace(label.as_string(), i).second) label.fail("duplicate label '" + label.as_string() + "'");
  }
  auto target = [&](const support::JsonField& f) {
    auto it = index.find(f.as_string());
    if (it == index.end()) f.fail("unknown label '" + f.as_string() + "'");
    return it->second;
  };
  MinskyProgram p;
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField f = list[i];
    MinskyInstruction ins;
    ins.label = f["label"].as_string();
    const std::string op = f["op"].as_string();
    auto counter = [&]() {
      const std::string c = f["counter"].as_string();
      if (c != "x" && c != "y") f["counter"].fail("expected counter \"x\" or \"y\"");
      return c == "x" ? 0 : 1;
    };
    if (op == "inc" || op == "dec") {
      f.expect_keys({"label", "op", "counter", "next"});
      ins.op = op == "inc" ? Op::inc : Op::dec;
      ins.counter = counter();
      ins.next = target(f["next"]);
    } else if (op == "jz") {
      f.expect_keys({"label", "op", "counter", "zero", "nonzero"});
      ins.op = Op::jz;
      ins.counter = counter();
      ins.next = target(f["zero"]);
      ins.other = target(f["nonzero"]);
    } else if (op == "halt") {
      f.expect_keys({"label", "op"});
      ins.op = Op::halt;
    } else {
      f["op"].fail("unknown instruction '" + op + "' (inc, dec, jz, halt)");
    }
    p.instructions.push_back(std::move(ins));
  }
  if (auto s = root.find("start")) p.start = target(*s);
  return p;
}

MinskyProgram read_minsky(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  return minsky_from_json(support::JsonField(doc, support::json_root_name(path)));
}

support::Json minsky_to_json(const MinskyProgram& p) {
  support::Json list = support::Json::array();
  for (const MinskyInstruction& ins : p.instructions) {
    support::Json j = {{"label", ins.label}, {"op", op_name(ins.op)}};
    if (ins.op == Op::inc || ins.op == Op::dec) {
      j["counter"] = counter_name(ins.counter);
      j["next"] = p.instructions[ins.next].label;
    } else if (ins.op == Op::jz) {
      j["counter"] = counter_name(ins.counter);
      j["zero"] = p.instructions[ins.next].label;
      j["nonzero"] = p.instructions[ins.other].label;
    }
    list.push_back(std::move(j));
  }
  return {{"start", p.instructions[p.start].label}, {"instructions", std::move(list)}};
}

std::string to_string(MinskyRun::Stop s) {
  switch (s) {
    case MinskyRun::Stop::steps: return "steps";
    case MinskyRun::Stop::halted: return "halted";
    case MinskyRun::Stop::blocked: return "blocked";
  }
  return "?";
}

MinskyRun run_minsky(const MinskyProgram& p, const MinskyConfiguration& from, std::uint64_t steps) {
  if (sgn(from.x) < 0 || sgn(from.y) < 0) throw InputError("--from", "Minsky counters are natural numbers");
  MinskyRun run;
  run.trace.push_back(from);
  for (std::uint64_t s = 0; s < steps; ++s) {
    MinskyConfiguration c = run.trace.back();
    const MinskyInstruction& ins = p.instructions[c.label];
    BigInt& counter = ins.counter == 0 ? c.x : c.y;
    switch (ins.op) {
      case Op::halt: run.stop = MinskyRun::Stop::halted; return run;
      case Op::inc: counter += 1; c.label = ins.next; break;
      case Op::dec:
        if (sgn(counter) == 0) {
          run.stop = MinskyRun::Stop::blocked;
          return run;
        }
        counter -= 1;
        c.label = ins.next;
        break;
      case Op::jz: c.label = sgn(counter) == 0 ? ins.next : ins.other; break;
    }
    run.trace.push_back(std::move(c));
  }
  return run;
}

GuardedMachine minsky_to_guarded(const MinskyProgram& p) {
  GuardedMachine g;
  Machine& m = g.machine;
  for (const MinskyInstruction& ins : p.instructions) g.state_of_label.push_back(m.add_state(ins.label));
  support::Json guards = support::Json::object();
  // Thm 2.3.1: t = (q, phi, (a, b), q') -> q_t with guard phi, (q, 0, 0, q_t), (q_t, a, b, q').
  auto add = [&](std::size_t from, const std::string& suffix, const std::string& phi, int dx, int dy,
                 std::size_t to) {
    const std::string name = p.instructions[from].label + "." + suffix;
    const StateId qt = m.add_state(name, "instructions[" + std::to_string(from) + "]");
    m.add_transition(g.state_of_label[from], 0, 0, qt);
    m.add_transition(qt, dx, dy, g.state_of_label[to]);
    guards[name] = phi;
  };
  for (std::size_t i = 0; i < p.instructions.size(); ++i) {
    const MinskyInstruction& ins = p.instructions[i];
    const std::string c = counter_name(ins.counter);
    const int dx = ins.counter == 0 ? 1 : 0, dy = ins.counter == 1 ? 1 : 0;
    switch (ins.op) {
      case Op::inc: add(i, "inc", "true", dx, dy, ins.next); break;
      case Op::dec: add(i, "dec", c + "!=0", -dx, -dy, ins.next); break;
      case Op::jz:
        add(i, "zero", c + "=0", 0, 0, ins.next);
        add(i, "nonzero", c + "!=0", 0, 0, ins.other);
        break;
      case Op::halt: break;
    }
  }
  m.guards = guards;
  g.guards = guards_from_json(m, m.guards, "converted program");
  return g;
}

std::string compare_runs(const MinskyProgram& p, const GuardedMachine& g, const MinskyConfiguration& from,
                         std::uint64_t steps) {
  const MinskyRun a = run_minsky(p, from, steps);
  const GuardedRun b = run_guarded(g.machine, g.guards, Configuration{g.state_of_label[from.label], from.x, from.y}, 2 * steps);
  if (b.stop == GuardedRun::Stop::nondeterministic)
    return "the guarded machine has " + std::to_string(b.choices.size()) + " enabled transitions at step " +
           std::to_string(b.taken.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    const MinskyConfiguration& c = a.trace[i];
    if (2 * i >= b.trace.size()) return "the guarded run stops before Minsky step " + std::to_string(i);
    const Configuration& d = b.trace[2 * i];
    if (d.state != g.state_of_label[c.label] || d.x != c.x || d.y != c.y)
      return "step " + std::to_string(i) + ": Minsky at " + p.instructions[c.label].label + "," + c.x.get_str() + "," +
             c.y.get_str() + ", guarded at " + format_configuration(g.machine, d);
  }
  const bool a_stopped = a.stop != MinskyRun::Stop::steps;
  const bool b_stopped = b.stop == GuardedRun::Stop::halted;
  if (a_stopped != b_stopped || (a_stopped && b.trace.size() != 2 * a.trace.size() - 1))
    return "the runs stop differently: Minsky " + to_string(a.stop) + " after " + std::to_string(a.trace.size() - 1) +
           " steps, guarded " + to_string(b.stop) + " after " + std::to_string(b.taken.size());
  return "";
}

namespace {
struct ProgramBuilder {
  MinskyProgram p;
  std::size_t add(const std::string& label, Op op, int counter = 0, std::size_t next = 0, std::size_t other = 0) {
    p.instructions.push_back(MinskyInstruction{label, op, counter, next, other});
    return p.instructions.size() - 1;
  }
};
}  // namespace

MinskyProgram minsky_addition() {
  ProgramBuilder b;  // L0: jz y -> H | L1;  L1: dec y -> L2;  L2: inc x -> L0;  H: halt
  b.add("loop", Op::jz, 1, 3, 1);
  b.add("take", Op::dec, 1, 2);
  b.add("give", Op::inc, 0, 0);
  b.add("halt", Op::halt);
  return b.p;
}

MinskyProgram minsky_multiply(int k) {
  // Move x into y k-fold, then y back into x.
  ProgramBuilder b;
  const std::size_t loop = b.add("loop", Op::jz, 0, 0, 0);
  const std::size_t take = b.add("take", Op::dec, 0, 0);
  std::vector<std::size_t> gives;
  for (int i = 0; i < k; ++i) gives.push_back(b.add("give" + std::to_string(i), Op::inc, 1, 0));
  const std::size_t back = b.add("back", Op::jz, 1, 0, 0);
  const std::size_t untake = b.add("untake", Op::dec, 1, 0);
  const std::size_t ungive = b.add("ungive", Op::inc, 0, back);
  const std::size_t halt = b.add("halt", Op::halt);
  auto& ins = b.p.instructions;
  ins[loop].next = back;
  ins[loop].other = take;
  ins[take].next = gives.empty() ? loop : gives[0];
  for (std::size_t i = 0; i < gives.size(); ++i) ins[gives[i]].next = i + 1 < gives.size() ? gives[i + 1] : loop;
  ins[back].next = halt;
  ins[back].other = untake;
  ins[untake].next = ungive;
  return b.p;
}

MinskyProgram minsky_doubling() { return minsky_multiply(2); }

MinskyProgram minsky_forever() {
  ProgramBuilder b;
  b.add("grow", Op::inc, 0, 0);
  return b.p;
}

MinskyProgram minsky_random(std::size_t n, support::Rng& rng) {
  ProgramBuilder b;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = i + 1 == n ? 3 : rng.below(10);
    const Op op = r < 3 ? Op::inc : r < 6 ? Op::dec : r < 9 ? Op::jz : Op::halt;
    std::string label = "L";
    label += std::to_string(i);  // (not "L" + ...: GCC 12 warns falsely on that, -Wrestrict)
    b.add(label, op, static_cast<int>(rng.below(2)), rng.below(n), rng.below(n));
  }
  return b.p;
}

}  // namespace footlab::automata
