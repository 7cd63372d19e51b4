/**
 * @file
 * The checkpoint entries of a transient driver's `Output` subsection.
 */
#ifndef ifem_base_checkpoint_parameters_h
#define ifem_base_checkpoint_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace ifem
{
  using namespace dealii;

  /** `Output/Checkpoint interval` and `Output/Restart`, parsed once. */
  struct CheckpointParameters
  {
    /** Write a checkpoint every n-th time step; 0: never. */
    unsigned int interval = 0;
    /** Continue from the checkpoint in the output directory. */
    bool restart = false;

    /**
     * Declares both entries in `Output`; @p contents says what the
     * driver's checkpoint holds (for the entry's description).
     */
    static void
    declare_parameters(ParameterHandler &prm, const std::string &contents);

    void
    parse_parameters(ParameterHandler &prm);
  };
} // namespace ifem

#endif
