/*
 * The `ifem` executable: reads a scene's .prm and hands it to the driver
 * its `Problem type` names. Nothing else lives here.
 */
#include <ifem/base/exceptions.h>
#include <ifem/base/parameters.h>
#include <ifem/default_scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <iostream>

namespace
{
  void
  print_help()
  {
    std::cout
      << "ifem: the Immersed Finite Element Method on deal.II\n\n"
         "Usage:\n"
         "  ifem [FILE.prm] [--set Section/Sub/entry=value ...]\n"
         "  mpirun -np N ifem FILE.prm ...   (the same, in parallel)\n"
         "  ifem FILE.prm --print-parameters (every entry of that problem)\n\n"
         "Without FILE.prm, ifem runs its embedded default scene ("
      << ifem::default_scene_name
      << ").\n"
         "--set overrides an entry after the file is read; a path is the\n"
         "subsections and the entry, separated by '/', e.g.\n"
         "  --set \"Mesh/Global refinements=5\"\n"
         "An unknown entry or an invalid value stops the run before any "
         "work\n(exit 1); a solve that fails stops it with a message (exit "
         "2).\n\nProblem types:\n";
    for (const auto &e : ifem::ProblemRegistry::entries())
      std::cout << "  " << e.name << ": " << e.description << "\n";
    std::cout << "\nEvery run writes parameters.prm, statistics.csv and the "
                 "field files\n(solution-NNNN.pvtu, solution.pvd; with "
                 "Output/Output format = hdf5\nsolution-NNNN.h5, "
                 "solution.xdmf) into its Output/Output directory.\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace dealii;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  try
    {
      const ifem::CommandLine cl = ifem::parse_command_line(argc, argv);
      if (cl.help)
        {
          if (root)
            print_help();
          return 0;
        }
      const std::string source =
        cl.parameter_file.empty() ? std::string(ifem::default_scene_name) :
                                    cl.parameter_file;
      const std::string text = cl.parameter_file.empty() ?
                                 std::string(ifem::default_scene_text) :
                                 ifem::read_file(cl.parameter_file);

      // First pass: only the problem type and dimension, everything else
      // is skipped; the second pass is strict.
      ParameterHandler top;
      ifem::declare_top_level_parameters(top);
      top.parse_input_from_string(text, "", true);
      for (const auto &[path, value] : cl.overrides)
        if (path == "Problem type" || path == "Dimension")
          ifem::set_parameter(top, path, value);
      const auto &entry = ifem::ProblemRegistry::get(top.get("Problem type"));
      const unsigned int dim = top.get_integer("Dimension");

      ParameterHandler prm;
      ifem::declare_top_level_parameters(prm);
      entry.declare_parameters(prm, text);
      ifem::parse_parameters(prm, text, source, cl.overrides);
      if (cl.print_parameters)
        {
          if (root)
            prm.print_parameters(std::cout, ParameterHandler::PRM);
          return 0;
        }
      auto problem = entry.create(dim, prm);
      problem->run();
    }
  catch (const ifem::InputError &e)
    {
      if (root)
        std::cerr << "ifem: input error: " << e.what() << std::endl;
      return 1;
    }
  catch (const ifem::SolverFailure &e)
    {
      if (root)
        std::cerr << "ifem: the run stopped: " << e.what() << std::endl;
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "ifem: unexpected error: " << e.what() << std::endl;
      return 3;
    }
  return 0;
}
