#include <ifem/base/checkpoint_parameters.h>

namespace ifem
{
  void
  CheckpointParameters::declare_parameters(ParameterHandler  &prm,
                                           const std::string &contents)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Checkpoint interval",
                      "0",
                      Patterns::Integer(0),
                      "Write a checkpoint (Output directory/checkpoint.*: "
                        + contents + ") every n-th time step; 0: never.");
    prm.declare_entry("Restart",
                      "false",
                      Patterns::Bool(),
                      "Continue from the checkpoint in the Output "
                      "directory: statistics.csv is kept up to the "
                      "checkpoint's step and appended from there on.");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    interval = prm.get_integer("Checkpoint interval");
    restart  = prm.get_bool("Restart");
    prm.leave_subsection();
  }
} // namespace ifem
