/**
 * @file
 * Time stepping parameters and the BDF coefficients all time-dependent
 * drivers share.
 */
#ifndef ifem_base_time_stepping_h
#define ifem_base_time_stepping_h

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>

namespace ifem
{
  using namespace dealii;

  /**
   * The `Time stepping` subsection: `Scheme` (steady, bdf1, bdf2),
   * `Time step`, `End time`.
   */
  struct TimeStepping
  {
    enum class Scheme
    {
      steady,
      bdf1,
      bdf2
    };

    Scheme scheme   = Scheme::steady;
    double dt       = 1.0;
    double end_time = 1.0;

    static void
    declare_parameters(ParameterHandler &prm);

    void
    parse_parameters(ParameterHandler &prm);

    bool
    is_steady() const
    {
      return scheme == Scheme::steady;
    }

    /** Number of steps to reach the end time (1 for a steady problem). */
    unsigned int
    n_steps() const;

    /**
     * The coefficients a_0, a_1, a_2 of du/dt ~ (a_0 u^{n+1} + a_1 u^n +
     * a_2 u^{n-1}) / dt for step number @p step (1-based): BDF2 starts with
     * one BDF1 step, the steady scheme has all zero.
     */
    std::array<double, 3>
    bdf_coefficients(const unsigned int step) const;

    /**
     * The coefficients of variable-step BDF2 for a step dt following one
     * of dt_old, with du/dt ~ (a_0 u^{n+1} + a_1 u^n + a_2 u^{n-1}) / dt and
     * w = dt / dt_old: a_0 = (1 + 2w)/(1 + w), a_1 = -(1 + w), a_2 = w^2/(1
     * + w). They differentiate quadratics in t exactly; w = 1 gives (3/2,
     * -2, 1/2).
     */
    static std::array<double, 3>
    bdf2_coefficients(const double dt, const double dt_old);
  };

  /**
   * The `Output` subsection: `Output directory`, `Output interval` (every
   * n-th step writes the field files; 0 writes only the last step),
   * `Write fields`, `Output format` (vtu: .pvtu + one .vtu per rank and
   * step, in a .pvd; hdf5: one .h5 per step, in an .xdmf).
   */
  struct OutputParameters
  {
    enum class Format
    {
      vtu,
      hdf5
    };

    std::string  directory    = "output";
    unsigned int interval     = 1;
    bool         write_fields = true;
    Format       format       = Format::vtu;

    static void
    declare_parameters(ParameterHandler  &prm,
                       const std::string &default_directory = "output");

    void
    parse_parameters(ParameterHandler &prm);

    /**
     * Creates the directory (on rank 0; all ranks wait for it). Throws
     * InputError naming it if it cannot be created.
     */
    void
    create_directory() const;

    /** directory + "/" + name */
    std::string
    file(const std::string &name) const;
  };
} // namespace ifem

#endif
