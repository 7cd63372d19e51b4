#include <ifem/base/exceptions.h>
#include <ifem/base/field_series.h>
#include <ifem/base/time_stepping.h>

#include <deal.II/base/data_out_base.h>

#include <array>
#include <filesystem>
#include <fstream>

#include <hdf5.h>

namespace ifem
{
  namespace
  {
    /** The sizes of the 1- or 2-dimensional data set @p name of @p file. */
    std::array<hsize_t, 2>
    data_set_dims(const hid_t file, const std::string &name)
    {
      std::array<hsize_t, 2> dims = {{0, 1}};
      const hid_t            set  = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      if (set < 0)
        return {{0, 0}};
      const hid_t space = H5Dget_space(set);
      const int   rank  = H5Sget_simple_extent_ndims(space);
      if (rank == 1 || rank == 2)
        H5Sget_simple_extent_dims(space, dims.data(), nullptr);
      H5Sclose(space);
      H5Dclose(set);
      return dims;
    }

    /**
     * The XDMF entry of a BASE.h5 that FieldSeries::write_hdf5 wrote (on
     * a restart): the numbers of nodes and cells and the dimension of each
     * field are those of its data sets. The meshes are of codimension 0,
     * so the dimension is that of the node coordinates.
     */
    XDMFEntry
    read_xdmf_entry(const std::string &path,
                    const std::string &filename,
                    const double       time)
    {
      const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (file < 0)
        throw InputError("cannot read '" + path
                         + "' to continue its series at a restart");
      const auto nodes = data_set_dims(file, "nodes");
      const auto cells = data_set_dims(file, "cells");
      XDMFEntry  entry(filename,
                      time,
                      nodes[0],
                      cells[0],
                      static_cast<unsigned int>(nodes[1]));
      H5G_info_t info;
      H5Gget_info(file, &info);
      for (hsize_t i = 0; i < info.nlinks; ++i)
        {
          const ssize_t     length = H5Lget_name_by_idx(file,
                                                    ".",
                                                    H5_INDEX_NAME,
                                                    H5_ITER_INC,
                                                    i,
                                                    nullptr,
                                                    0,
                                                    H5P_DEFAULT);
          std::vector<char> buffer(length + 1, '\0');
          H5Lget_name_by_idx(file,
                             ".",
                             H5_INDEX_NAME,
                             H5_ITER_INC,
                             i,
                             buffer.data(),
                             buffer.size(),
                             H5P_DEFAULT);
          const std::string set(buffer.data());
          if (set != "nodes" && set != "cells")
            entry.add_attribute(set,
                                static_cast<unsigned int>(
                                  data_set_dims(file, set)[1]));
        }
      H5Fclose(file);
      if (nodes[0] == 0 || cells[0] == 0)
        throw InputError("'" + path + "' has no nodes or cells");
      return entry;
    }
  } // namespace

  FieldSeries::FieldSeries(const OutputParameters &output,
                           const std::string      &name,
                           const MPI_Comm          comm)
      : directory(output.directory)
      , name(name)
      , use_hdf5(output.format == OutputParameters::Format::hdf5)
      , comm(comm)
  {}

  FieldSeries::~FieldSeries() = default;

  template <int dim, int spacedim>
  std::string
  FieldSeries::write_hdf5(const DataOutInterface<dim, spacedim> &data_out,
                          const std::string                     &base,
                          const double                           time)
  {
    AssertThrow(use_hdf5, ExcMessage("FieldSeries: the format is vtu"));
    // The vertices a rank's cells share stay apart: each carries its cell's
    // value of a discontinuous or cell field, as in the vtu files.
    DataOutBase::DataOutFilter filter(
      DataOutBase::DataOutFilterFlags(false, true));
    data_out.write_filtered_data(filter);
    const std::string filename = base + ".h5";
    data_out.write_hdf5_parallel(filter, directory + "/" + filename, comm);
    xdmf_entries.push_back(
      data_out.create_xdmf_entry(filter, filename, time, comm));
    records.emplace_back(time, filename);
    data_out.write_xdmf_file(xdmf_entries,
                             directory + "/" + name + ".xdmf",
                             comm);
    return filename;
  }

  void
  FieldSeries::add(const double time, const std::string &filename)
  {
    AssertThrow(!use_hdf5, ExcMessage("FieldSeries: the format is hdf5"));
    records.emplace_back(time, filename);
    write_pvd();
  }

  bool
  FieldSeries::add_existing(const std::string &base, const double time)
  {
    const auto exists = [&](const std::string &f) {
      return std::filesystem::exists(directory + "/" + f);
    };
    if (use_hdf5)
      {
        const std::string filename = base + ".h5";
        if (!exists(filename))
          return false;
        xdmf_entries.push_back(
          read_xdmf_entry(directory + "/" + filename, filename, time));
        records.emplace_back(time, filename);
        return true;
      }
    for (const std::string extension : {".pvtu", ".vtu"})
      if (exists(base + extension))
        {
          add(time, base + extension);
          return true;
        }
    return false;
  }

  void
  FieldSeries::write_pvd() const
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::ofstream out(directory + "/" + name + ".pvd");
    DataOutBase::write_pvd_record(out, records);
  }

  template std::string
  FieldSeries::write_hdf5(const DataOutInterface<2, 2> &,
                          const std::string &,
                          const double);
  template std::string
  FieldSeries::write_hdf5(const DataOutInterface<3, 3> &,
                          const std::string &,
                          const double);
} // namespace ifem
