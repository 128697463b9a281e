// The dense active-set QP solver against Ipopt on random strictly convex QPs.
#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <gtest/gtest.h>

#include "planners/approx/qp.hpp"
#include "support/rng.hpp"

using namespace footlab::planners::approx;
using footlab::support::Rng;

namespace {

// minimise 1/2 x'Gx + a'x subject to N'x >= b, as an Ipopt NLP.
class QpNlp : public Ipopt::TNLP {
 public:
  explicit QpNlp(const QpProblem& qp) : qp_(qp) {}
  Eigen::VectorXd solution;
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(qp_.G.rows());
    m = static_cast<Ipopt::Index>(qp_.N.cols());
    nnz_jac = n * m;
    nnz_h = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) xl[i] = -1e19, xu[i] = 1e19;
    for (Ipopt::Index j = 0; j < m; ++j) gl[j] = qp_.b(j), gu[j] = 1e19;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = 0;
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    Eigen::Map<const Eigen::VectorXd> v(x, n);
    f = 0.5 * v.dot(qp_.G * v) + qp_.a.dot(v);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd>(g, n) = qp_.G * v + qp_.a;
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::Map<Eigen::VectorXd>(g, m) = qp_.N.transpose() * v;
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* row,
                  Ipopt::Index* col, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Ipopt::Index j = 0; j < m; ++j)
      for (Ipopt::Index i = 0; i < n; ++i, ++k) {
        if (values) values[k] = qp_.N(i, j);
        else row[k] = j, col[k] = i;
      }
    return true;
  }
  bool eval_h(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* row, Ipopt::Index* col, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Ipopt::Index i = 0; i < n; ++i)
      for (Ipopt::Index j = 0; j <= i; ++j, ++k) {
        if (values) values[k] = obj_factor * qp_.G(i, j);
        else row[k] = i, col[k] = j;
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn s, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    solution = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const QpProblem& qp_;
};

QpProblem random_qp(Rng& rng, bool feasible) {
  const int n = static_cast<int>(rng.between(2, 8)), p = static_cast<int>(rng.between(1, 20));
  QpProblem qp;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = rng.normal();
  qp.G = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.a.resize(n);
  for (int i = 0; i < n; ++i) qp.a(i) = 3 * rng.normal();
  qp.N.resize(n, p);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < p; ++j) qp.N(i, j) = rng.normal();
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0(i) = rng.normal();
  qp.b = qp.N.transpose() * x0;
  for (int j = 0; j < p; ++j) qp.b(j) -= feasible ? rng.uniform() : -rng.uniform();
  return qp;
}

}  // namespace

TEST(Qp, MatchesIpoptOnRandomFeasibleQps) {
  Rng rng(7);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-11);
  app->Options()->SetNumericValue("bound_relax_factor", 0);  // exact feasibility, like ours
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const QpProblem qp = random_qp(rng, true);
    const QpResult ours = solve_qp(qp);
    ASSERT_EQ(ours.status, QpResult::Status::optimal) << "trial " << trial;
    // Our own KKT conditions: feasibility, dual feasibility, stationarity, complementarity.
    const Eigen::VectorXd slack = qp.N.transpose() * ours.x - qp.b;
    EXPECT_GE(slack.minCoeff(), -1e-8);
    EXPECT_GE(ours.multipliers.minCoeff(), -1e-10);
    EXPECT_LT((qp.G * ours.x + qp.a - qp.N * ours.multipliers).norm(), 1e-7 * (1 + qp.a.norm()));
    EXPECT_LT(std::abs(ours.multipliers.dot(slack)), 1e-7);
    Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(qp);
    app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    if (nlp->status != Ipopt::SUCCESS) continue;
    ++compared;
    EXPECT_LT((ours.x - nlp->solution).norm(), 1e-5 * (1 + ours.x.norm())) << "trial " << trial;
    const double ipopt_objective = 0.5 * nlp->solution.dot(qp.G * nlp->solution) + qp.a.dot(nlp->solution);
    EXPECT_NEAR(ours.objective, ipopt_objective, 1e-6 * (1 + std::abs(ipopt_objective)));
  }
  EXPECT_GE(compared, 190);
}

TEST(Qp, DetectsInfeasibility) {
  QpProblem qp;
  qp.G = Eigen::MatrixXd::Identity(2, 2);
  qp.a = Eigen::VectorXd::Zero(2);
  qp.N.resize(2, 2);
  qp.N << 1, -1, 0, 0;  // x1 >= 1 and -x1 >= 0
  qp.b.resize(2);
  qp.b << 1, 0;
  EXPECT_EQ(solve_qp(qp).status, QpResult::Status::infeasible);
}

TEST(Qp, UnconstrainedMinimumWhenFeasible) {
  QpProblem qp;
  qp.G = 2 * Eigen::MatrixXd::Identity(2, 2);
  qp.a = Eigen::Vector2d(-2, -4);  // minimum at (1, 2)
  qp.N = Eigen::MatrixXd::Identity(2, 2);
  qp.b = Eigen::Vector2d(0, 0);
  const QpResult r = solve_qp(qp);
  ASSERT_EQ(r.status, QpResult::Status::optimal);
  EXPECT_NEAR(r.x(0), 1, 1e-12);
  EXPECT_NEAR(r.x(1), 2, 1e-12);
}
