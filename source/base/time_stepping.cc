#include <ifem/base/exceptions.h>
#include <ifem/base/time_stepping.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <filesystem>

namespace ifem
{
  void
  TimeStepping::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    prm.declare_entry("Scheme",
                      "steady",
                      Patterns::Selection("steady|bdf1|bdf2"),
                      "steady: Newton on the steady equations; bdf1: "
                      "backward Euler (the paper's); bdf2: second order.");
    prm.declare_entry("Time step",
                      "0.01",
                      Patterns::Double(0., Patterns::Double::max_double_value),
                      "Fixed time step dt.");
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0.),
                      "The run stops at this time.");
    prm.leave_subsection();
  }

  void
  TimeStepping::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    const std::string s = prm.get("Scheme");
    scheme              = s == "steady" ? Scheme::steady
                          : s == "bdf1" ? Scheme::bdf1
                                        : Scheme::bdf2;
    dt                  = prm.get_double("Time step");
    end_time            = prm.get_double("End time");
    prm.leave_subsection();
    if (!is_steady() && !(dt > 0))
      throw InputError("Time stepping/Time step must be positive, not "
                       + std::to_string(dt));
  }

  unsigned int
  TimeStepping::n_steps() const
  {
    if (is_steady())
      return 1;
    return static_cast<unsigned int>(std::ceil(end_time / dt - 1e-8));
  }

  std::array<double, 3>
  TimeStepping::bdf_coefficients(const unsigned int step) const
  {
    switch (scheme)
      {
        case Scheme::steady:
          return {{0., 0., 0.}};
        case Scheme::bdf1:
          return {{1., -1., 0.}};
        case Scheme::bdf2:
          if (step <= 1)
            return {{1., -1., 0.}};
          return {{1.5, -2., 0.5}};
      }
    return {{0., 0., 0.}};
  }

  std::array<double, 3>
  TimeStepping::bdf2_coefficients(const double dt, const double dt_old)
  {
    const double w = dt / dt_old;
    return {{(1. + 2. * w) / (1. + w), -(1. + w), w * w / (1. + w)}};
  }

  void
  OutputParameters::declare_parameters(ParameterHandler  &prm,
                                       const std::string &default_directory)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Output directory",
                      default_directory,
                      Patterns::DirectoryName(),
                      "Folder for parameters.prm, statistics.csv and the "
                      "field files; created if missing.");
    prm.declare_entry("Output interval",
                      "1",
                      Patterns::Integer(0),
                      "Write field files every n-th step (0: only the "
                      "last step).");
    prm.declare_entry("Write fields",
                      "true",
                      Patterns::Bool(),
                      "Write the field files at all.");
    prm.declare_entry("Output format",
                      "vtu",
                      Patterns::Selection("vtu|hdf5"),
                      "vtu: per output step NAME-NNNN.pvtu with one "
                      "NAME-NNNN.RRRR.vtu per rank, listed in NAME.pvd; "
                      "hdf5: per output step one NAME-NNNN.h5 with the "
                      "mesh and fields of all ranks, listed in NAME.xdmf "
                      "(a time series in ParaView), for runs on many ranks.");
    prm.leave_subsection();
  }

  void
  OutputParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    directory    = prm.get("Output directory");
    interval     = prm.get_integer("Output interval");
    write_fields = prm.get_bool("Write fields");
    format = prm.get("Output format") == "hdf5" ? Format::hdf5 : Format::vtu;
    prm.leave_subsection();
  }

  void
  OutputParameters::create_directory() const
  {
    int ok = 1;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::error_code ec;
        std::filesystem::create_directories(directory, ec);
        ok = std::filesystem::is_directory(directory) ? 1 : 0;
      }
    ok = Utilities::MPI::min(ok, MPI_COMM_WORLD);
    if (!ok)
      throw InputError("Output/Output directory: cannot create '" + directory
                       + "'");
  }

  std::string
  OutputParameters::file(const std::string &name) const
  {
    return directory + "/" + name;
  }
} // namespace ifem
