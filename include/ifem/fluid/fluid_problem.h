/**
 * @file
 * The fluid-only driver, `Problem type = fluid`: reads the .prm, runs a
 * NavierStokes solver steady or in time, and writes the output contract
 * (parameters.prm, statistics.csv, solution-NNNN.pvtu + solution.pvd, the
 * monitors and line probes).
 */
#ifndef ifem_fluid_fluid_problem_h
#define ifem_fluid_fluid_problem_h

#include <ifem/base/checkpoint_parameters.h>
#include <ifem/base/parameters.h>
#include <ifem/base/time_stepping.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fluid/parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>

namespace ifem
{
  class Statistics;

  namespace fluid
  {
    template <int dim>
    class Monitors;

    /**
     * Runs one fluid scene. The constructor parses and checks all
     * parameters (an InputError names the entry); run() creates the mesh,
     * solves, and writes the output. A Newton failure writes the last good
     * step and throws SolverFailure naming the step.
     */
    template <int dim>
    class FluidProblem : public Problem
    {
    public:
      static void
      declare_parameters(ParameterHandler &prm);

      explicit FluidProblem(ParameterHandler &prm);
      ~FluidProblem() override;

      void
      run() override;

      /** The solver, e.g. for a test that inspects the solution. */
      NavierStokes<dim> &
      solver();

    private:
      /** One row of statistics.csv and the progress line. */
      void
      record_step(const SolveInfo &info, const double wall_time);

      ParameterHandler                  &prm;
      NavierStokesParameters             params;
      OutputParameters                   output;
      std::unique_ptr<NavierStokes<dim>> ns;
      std::unique_ptr<Monitors<dim>>     monitors;
      std::unique_ptr<Statistics>        statistics;
      /** `Output/Checkpoint interval` and `Output/Restart`. */
      CheckpointParameters checkpointing;
    };
  } // namespace fluid
} // namespace ifem

#endif
