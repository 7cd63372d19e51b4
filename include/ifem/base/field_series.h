/**
 * @file
 * The time series of a writer's field files, in the format of
 * `Output/Output format`.
 */
#ifndef ifem_base_field_series_h
#define ifem_base_field_series_h

#include <deal.II/base/mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class DataOutInterface;
  class XDMFEntry;
} // namespace dealii

namespace ifem
{
  using namespace dealii;

  struct OutputParameters;

  /**
   * The field files of one writer (the fluid, a solid, the electric
   * field) over the steps of a run, and the file that lists them with
   * their times: NAME.pvd (format vtu: the writer's .pvtu/.vtu files,
   * one piece per rank) or NAME.xdmf (format hdf5: one BASE.h5 per step
   * holding the mesh and the fields of all ranks). Rank 0 rewrites the
   * list at every step, so that an interrupted run leaves a valid one.
   */
  class FieldSeries
  {
  public:
    /** The series NAME.pvd or NAME.xdmf in `output`'s directory. */
    FieldSeries(const OutputParameters &output,
                const std::string      &name,
                const MPI_Comm          comm = MPI_COMM_WORLD);
    ~FieldSeries();

    /** Whether the format is hdf5 (otherwise vtu). */
    bool
    hdf5() const
    {
      return use_hdf5;
    }

    /**
     * Format hdf5: writes BASE.h5 (all ranks, collective) from the built
     * patches of @p data_out and adds it at @p time. Returns "BASE.h5".
     */
    template <int dim, int spacedim>
    std::string
    write_hdf5(const DataOutInterface<dim, spacedim> &data_out,
               const std::string                     &base,
               const double                           time);

    /** Format vtu: adds the .pvtu or .vtu @p filename the writer wrote. */
    void
    add(const double time, const std::string &filename);

    /**
     * Restart: adds the file of the step @p base (BASE.h5, or BASE.pvtu,
     * or BASE.vtu) that a run before this one wrote, if it exists, at
     * @p time. Returns whether it did. The list file is rewritten at the
     * next step.
     */
    bool
    add_existing(const std::string &base, const double time);

    /** The (time, file name) of the steps in the series. */
    const std::vector<std::pair<double, std::string>> &
    entries() const
    {
      return records;
    }

  private:
    void
    write_pvd() const;

    std::string                                 directory;
    std::string                                 name;
    bool                                        use_hdf5;
    MPI_Comm                                    comm;
    std::vector<std::pair<double, std::string>> records;
    /** Format hdf5: the entries of NAME.xdmf, one per record. */
    std::vector<XDMFEntry> xdmf_entries;
  };
} // namespace ifem

#endif
