// What the blood-scene test programs share: their numeric options, the
// .prm as the run reads it, and the shear cell's walls.
#ifndef ifem_tests_scenes_common_h
#define ifem_tests_scenes_common_h

#include <ifem/base/parameters.h>
#include <ifem/fsi/fsi_problem.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include "../fsi/common.h"

namespace ifem_tests
{
  /** The number after @p key (its last occurrence), or @p fallback. */
  inline double
  option(const Options &options, const std::string &key, const double fallback)
  {
    const auto v = options[key];
    return v.empty() ? fallback : std::stod(v.back());
  }

  /** The 2d FSI .prm @p prm_file with @p overrides, parsed into @p prm as
      build/ifem reads it. */
  inline void
  read_fsi_parameters(const std::string        &prm_file,
                      const Overrides          &overrides,
                      dealii::ParameterHandler &prm)
  {
    std::ifstream      in(prm_file);
    std::ostringstream text;
    text << in.rdbuf();
    ifem::declare_top_level_parameters(prm);
    ifem::fsi::FSIProblem<2>::declare_parameters(prm, text.str());
    ifem::parse_parameters(prm, text.str(), prm_file, overrides);
  }

  /** The box height of `Mesh/Grid arguments` (subdivided_hyper_rectangle). */
  inline double
  box_height(dealii::ParameterHandler &prm)
  {
    using dealii::Utilities::split_string_list;
    using dealii::Utilities::string_to_double;
    prm.enter_subsection("Mesh");
    const auto parts = split_string_list(prm.get("Grid arguments"), ':');
    prm.leave_subsection();
    const auto lower = string_to_double(split_string_list(parts[1]));
    const auto upper = string_to_double(split_string_list(parts[2]));
    return upper[1] - lower[1];
  }

  inline std::string
  number_text(const double v)
  {
    std::ostringstream t;
    t << std::setprecision(10) << v;
    return t.str();
  }

  /** The shear cell's walls (Boundary condition 1 at y = 0, 2 at y = H)
      at -+@p U0, the time step @p dt and the end time @p end. */
  inline Overrides
  shear_overrides(const double U0, const double dt, const double end)
  {
    return {{"Boundary conditions/Boundary condition 1/Velocity",
             number_text(-U0) + "; 0"},
            {"Boundary conditions/Boundary condition 2/Velocity",
             number_text(U0) + "; 0"},
            {"Time stepping/Time step", number_text(dt)},
            {"Time stepping/End time", number_text(end)}};
  }
} // namespace ifem_tests

#endif
