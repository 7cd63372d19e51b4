// Shared by the tests of the hdf5 output: an .h5 file read back with the
// HDF5 C API, and the steps an .xdmf file lists (time, and per data item
// the .h5 file, data set and dimensions it names).
#ifndef ifem_tests_hdf5_files_h
#define ifem_tests_hdf5_files_h

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <hdf5.h>

namespace ifem_tests
{
  /** A data set of an .h5 file as doubles, row-major, with its sizes. */
  struct H5Table
  {
    std::vector<hsize_t> dims;
    std::vector<double>  values;

    std::size_t
    n_rows() const
    {
      return dims.empty() ? 0 : dims[0];
    }
    std::size_t
    n_columns() const
    {
      return dims.size() < 2 ? 1 : dims[1];
    }
    double
    operator()(const std::size_t row, const std::size_t column) const
    {
      return values[row * n_columns() + column];
    }
  };

  /** The data set @p name of @p filename (empty if either is missing). */
  inline H5Table
  read_h5(const std::string &filename, const std::string &name)
  {
    H5Table table;
    if (!std::filesystem::exists(filename))
      return table;
    const hid_t file = H5Fopen(filename.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
      return table;
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0)
      {
        const hid_t set   = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        table.dims.resize(H5Sget_simple_extent_ndims(space));
        H5Sget_simple_extent_dims(space, table.dims.data(), nullptr);
        std::size_t n = 1;
        for (const auto d : table.dims)
          n *= d;
        table.values.resize(n);
        // converted from the stored type (float, double or integer)
        H5Dread(set,
                H5T_NATIVE_DOUBLE,
                H5S_ALL,
                H5S_ALL,
                H5P_DEFAULT,
                table.values.data());
        H5Sclose(space);
        H5Dclose(set);
      }
    H5Fclose(file);
    return table;
  }

  /** One data item of an .xdmf step: FILE.h5:/SET with its Dimensions. */
  struct XdmfItem
  {
    std::string              file;
    std::string              set;
    std::vector<std::size_t> dims;
  };

  /** One step (a uniform grid) of an .xdmf time series. */
  struct XdmfStep
  {
    double                time = -1;
    std::vector<XdmfItem> items;
    std::string           text;
  };

  /** The steps of @p filename, in order (none if it is missing). */
  inline std::vector<XdmfStep>
  read_xdmf(const std::string &filename)
  {
    std::ifstream      in(filename);
    std::ostringstream all;
    all << in.rdbuf();
    const std::string     text = all.str();
    std::vector<XdmfStep> steps;
    const std::string     open = "<Grid Name=\"mesh\"";
    for (auto at = text.find(open); at != std::string::npos;)
      {
        const auto end  = text.find("</Grid>", at);
        const auto next = text.find(open, at + open.size());
        XdmfStep   step;
        step.text = text.substr(at, end - at);
        std::smatch m;
        if (std::regex_search(step.text,
                              m,
                              std::regex("<Time Value=\"([^\"]+)\"")))
          step.time = std::stod(m[1]);
        const std::regex item("<DataItem Dimensions=\"([0-9 "
                              "]+)\"[^>]*>\\s*([^:<\\s]+):/([^<\\s]+)");
        for (std::sregex_iterator i(step.text.begin(), step.text.end(), item);
             i != std::sregex_iterator();
             ++i)
          {
            XdmfItem           x;
            std::istringstream dims((*i)[1]);
            for (std::size_t d; dims >> d;)
              x.dims.push_back(d);
            x.file = (*i)[2];
            x.set  = (*i)[3];
            step.items.push_back(x);
          }
        steps.push_back(step);
        at = next;
      }
    return steps;
  }

  /** The files in @p directory whose name ends in @p extension. */
  inline std::vector<std::string>
  files_ending_in(const std::string &directory, const std::string &extension)
  {
    std::vector<std::string> names;
    for (const auto &f : std::filesystem::directory_iterator(directory))
      {
        const std::string n = f.path().filename().string();
        if (n.size() >= extension.size()
            && n.compare(n.size() - extension.size(),
                         extension.size(),
                         extension)
                 == 0)
          names.push_back(n);
      }
    std::sort(names.begin(), names.end());
    return names;
  }

  /**
   * Whether every data item of every step of @p xdmf names an existing
   * data set (in the .xdmf's directory) of the dimensions it states.
   */
  inline bool
  xdmf_items_exist(const std::string           &directory,
                   const std::vector<XdmfStep> &steps)
  {
    for (const auto &s : steps)
      {
        if (s.items.empty())
          return false;
        for (const auto &x : s.items)
          {
            const H5Table t = read_h5(directory + "/" + x.file, x.set);
            std::vector<std::size_t> dims(t.dims.begin(), t.dims.end());
            if (t.values.empty() || dims != x.dims)
              return false;
          }
      }
    return true;
  }
} // namespace ifem_tests

#endif
