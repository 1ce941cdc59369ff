#include "tspcn/model_export.hpp"

#include <fmt/format.h>

#include <ostream>
#include <stdexcept>

#include "milp/lp_writer.hpp"
#include "seed_models/paper_models.hpp"
#include "tspcn/solve.hpp"

namespace tspcn {

void export_model(std::ostream& out, const Instance& instance, const std::string& model, int arcs) {
  if (!instance.route().closed())
    throw std::invalid_argument(
        "the paper's models are of closed tours: an open route cannot be "
        "exported");
  const std::string targets =
      fmt::format("{} targets (target 0 is the paper's circle 1{})", instance.size(),
                  instance.has_depot() ? ", the depot" : "");
  if (model == "t0") {
    const milp::Model m = seed_models::build_t0(instance);
    milp::write_lp(out, m,
                   fmt::format("tspcn {}: model T0 (Nedjati & Vizvari), {}\n"
                               "big-M form |p_i - p_j| <= dis_i_j + M (1 - p_i_j), M = {:.17g},\n"
                               "written as cones a^2 + b^2 - t^2 <= 0 with t >= 0",
                               version(), targets, seed_models::t0_big_m(instance)));
  } else if (model == "t1") {
    const seed_models::T1Model t1 =
        seed_models::build_t1(instance, arcs, seed_models::Subtours::mtz);
    milp::write_lp(out, t1.arcs.model,
                   fmt::format("tspcn {}: model T1 (Nedjati & Vizvari), {}, {} arcs per circle\n"
                               "x_i_j_k_l: from arc midpoint k of circle i to midpoint l of j",
                               version(), targets, arcs));
  } else {
    throw std::invalid_argument("unknown model '" + model + "' (t0 or t1)");
  }
}

}  // namespace tspcn
