// FSIProblem: the solids of one FSI/Solids subsection (one solid or its
// copies), the copies' aggregate statistics and the near-contact warning.

#include <ifem/base/exceptions.h>
#include <ifem/base/functions.h>
#include <ifem/base/mesh.h>
#include <ifem/base/statistics.h>
#include <ifem/coupling/transfer.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/fsi/copies.h>
#include <ifem/fsi/fsi_problem.h>
#include <ifem/physics/surface_search.h>
#include <ifem/solid/solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include "solid_data.h"

namespace ifem
{
  namespace fsi
  {
    namespace
    {
      /** The solid's mesh as its Solid makes it, serial, unplaced. */
      template <int dim>
      void
      make_solid_mesh(const solid::SolidParameters<dim> &params,
                      Triangulation<dim>                &tria)
      {
        create_mesh(tria, params.mesh);
        if (params.mesh_transformation.empty())
          return;
        const auto map = make_function<dim>(params.mesh_transformation,
                                            dim,
                                            "Solid/Mesh transformation");
        GridTools::transform(
          [&map](const Point<dim> &p) {
            Point<dim> q;
            for (unsigned int d = 0; d < dim; ++d)
              q[d] = map->value(p, d);
            return q;
          },
          tria);
      }
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::create_solids(const std::string &name)
    {
      try
        {
          prm.enter_subsection(name);
        }
      catch (...)
        {
          throw InputError("FSI/Solids: no subsection '" + name
                           + "' was declared (a --set of FSI/Solids "
                             "cannot add solids; name them in the file)");
        }
      solid::SolidParameters<dim> solid_params;
      CopiesParameters<dim>       copies;
      try
        {
          solid_params.parse_parameters(prm);
        }
      catch (const InputError &e)
        {
          prm.leave_subsection();
          throw InputError(name + "/" + e.what());
        }
      ReEntryParameters re_entry_parameters;
      try
        {
          prm.enter_subsection("Re-entry");
          re_entry_parameters.parse_parameters(prm);
          prm.leave_subsection();
        }
      catch (const InputError &e)
        {
          prm.leave_subsection();
          prm.leave_subsection();
          throw InputError(name + "/" + e.what());
        }
      try
        {
          copies.parse_parameters(prm, name);
        }
      catch (const InputError &)
        {
          prm.leave_subsection();
          throw;
        }
      prm.leave_subsection();
      for (const auto &entry : solid_params.set_entries_unused_in_fsi())
        throw InputError(name + "/" + entry
                         + ": not used by Problem type = fsi (the solid moves "
                           "with the fluid, FSI/Gravity acts on it, and the "
                           "FSI Output decides its output); remove the entry");
      solid_params.output.write_fields = output.write_fields;
      solid_params.output.format       = output.format;

      Triangulation<dim> shape;
      make_solid_mesh(solid_params, shape);
      const double h = GridTools::minimal_cell_diameter(shape);

      const auto add = [&](const std::string                 &solid_name,
                           const solid::SolidParameters<dim> &p,
                           const int                          group) {
        if (std::find(solid_names.begin(), solid_names.end(), solid_name)
            != solid_names.end())
          throw InputError("FSI/Solids: '" + solid_name
                           + "' is the name of two solids (the copies of a "
                             "solid NAME are NAME_1, NAME_2, ...)");
        auto s          = std::make_unique<SolidData>();
        s->name         = solid_name;
        s->group        = group;
        s->element_size = h;
        auto params     = p;
        // the solid's field files go into a folder of the FSI output
        params.output.directory = output.file(solid_name);
        try
          {
            s->solid = std::make_unique<solid::Solid<dim>>(params, comm);
          }
        catch (const InputError &e)
          {
            throw InputError(name + "/" + e.what());
          }
        s->re_entry_parameters = re_entry_parameters;
        // a group's copies are rigid if the group is
        s->rigid = std::find(this->params.rigid_solids.begin(),
                             this->params.rigid_solids.end(),
                             name)
                   != this->params.rigid_solids.end();
        if (s->rigid && s->solid->has_clamped_components())
          throw InputError(name
                           + "/Solid/Dirichlet boundaries: a rigid solid "
                             "(FSI/Rigid solids) cannot be held");
        std::set<unsigned int> nodes;
        for (const auto &face : s->solid->surface_quadrature().face_nodes)
          nodes.insert(face.begin(), face.end());
        s->surface_nodes.assign(nodes.begin(), nodes.end());
        s->nodes   = std::make_unique<coupling::Transfer<dim>>(coupling_params);
        s->qpoints = std::make_unique<coupling::Transfer<dim>>(coupling_params);
        solids.push_back(std::move(s));
        solid_names.push_back(solid_name);
      };

      if (!copies.active())
        {
          add(name, solid_params, -1);
          return;
        }
      if (!solid_params.monitor_points.empty())
        throw InputError(name
                         + "/Solid/Monitor points: a solid with copies "
                           "has none (their names would repeat)");
      if (!coarse_fluid_mesh)
        {
          // the coarse cells of the fluid mesh are the domain the copies
          // must lie in (straight cells: conservative on curved walls)
          MeshParameters mesh     = fluid_params.mesh;
          mesh.global_refinements = 0;
          mesh.local_refinement_boxes.clear();
          coarse_fluid_mesh = std::make_unique<Triangulation<dim>>();
          create_mesh(*coarse_fluid_mesh, mesh);
        }
      const auto placements
        = place_copies(copies, shape, *coarse_fluid_mesh, name);
      CopyGroup group;
      group.name                = name;
      group.first               = solids.size();
      group.size                = placements.size();
      group.per_cell_statistics = copies.per_cell_statistics;
      group.cluster_distance
        = copies.cluster_distance > 0 ? copies.cluster_distance : h;
      copy_groups.push_back(group);
      for (unsigned int k = 0; k < placements.size(); ++k)
        {
          auto p      = solid_params;
          p.placement = {placements[k]};
          add(name + "_" + std::to_string(k + 1), p, copy_groups.size() - 1);
        }
    }

    namespace
    {
      /** The current positions of the solid's boundary nodes. */
      template <typename SolidData>
      auto
      surface_positions(const SolidData &s)
      {
        const auto x = s.solid->current_positions();
        std::vector<std::decay_t<decltype(x[0])>> p;
        p.reserve(s.surface_nodes.size());
        for (const unsigned int n : s.surface_nodes)
          p.push_back(x[n]);
        return p;
      }
    } // namespace

    template <int dim>
    void
    FSIProblem<dim>::record_group_statistics(const CopyGroup &group)
    {
      Statistics                          &st   = *statistics;
      const char                          *xyz  = "xyz";
      double                               mean = 0, max = 0, volume = 0;
      Tensor<1, dim>                       moment;
      std::vector<std::vector<Point<dim>>> surfaces;
      for (unsigned int k = group.first; k < group.first + group.size; ++k)
        {
          const SolidData &s   = *solids[k];
          const auto       in  = s.solid->integrals(s.v);
          const double     dVV = std::abs(in.volume - s.volume_0) / s.volume_0;
          mean += dVV / group.size;
          max = std::max(max, dVV);
          volume += in.volume;
          moment += in.volume * in.centroid;
          surfaces.push_back(surface_positions(s));
        }
      const auto pairs = physics::close_pairs(surfaces, group.cluster_distance);
      st.add_value(group.name + "_mean_volume_change", mean);
      st.add_value(group.name + "_max_volume_change", max);
      st.add_value(group.name + "_clusters",
                   physics::count_clusters(group.size, pairs));
      for (unsigned int d = 0; d < dim; ++d)
        st.add_value(group.name + "_" + xyz[d], moment[d] / volume);
    }

    template <int dim>
    void
    FSIProblem<dim>::check_near_contacts()
    {
      if (solids.size() < 2)
        return;
      std::vector<std::vector<Point<dim>>> surfaces;
      double                               h = 0;
      for (const auto &s : solids)
        {
          surfaces.push_back(surface_positions(*s));
          h = std::max(h, s->element_size);
        }
      std::vector<double> distances;
      const auto          pairs = physics::close_pairs(surfaces, h, &distances);
      for (unsigned int i = 0; i < pairs.size(); ++i)
        {
          const auto [a, b] = pairs[i];
          const double h_ab
            = std::min(solids[a]->element_size, solids[b]->element_size);
          if (!(distances[i] < h_ab)
              || std::find(warned_pairs.begin(), warned_pairs.end(), pairs[i])
                   != warned_pairs.end())
            continue;
          bool held_apart = false;
          for (const auto &term : interaction_terms)
            held_apart = held_apart || term->acts_between(a, b);
          if (held_apart)
            continue;
          warned_pairs.push_back(pairs[i]);
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            std::cerr << "fsi: warning: the solids '" << solids[a]->name
                      << "' and '" << solids[b]->name << "' are "
                      << distances[i] << " apart at t = " << ns->time()
                      << ", closer than one solid cell (" << h_ab
                      << "), and no interaction term acts between them "
                         "(Interactions/Terms): they may overlap"
                      << std::endl;
        }
    }

    template <int dim>
    void
    FSIProblem<dim>::check_initial_overlaps() const
    {
      const auto box_of
        = [](const std::vector<Point<dim>> &x) { return BoundingBox<dim>(x); };
      std::vector<BoundingBox<dim>> boxes;
      for (const auto &s : solids)
        boxes.push_back(box_of(s->solid->current_positions()));
      const auto in_other = [this](const SolidData &a, const SolidData &b) {
        const auto x      = surface_positions(a);
        const auto inside = b.solid->contains(x);
        for (unsigned int i = 0; i < x.size(); ++i)
          if (inside[i])
            {
              std::ostringstream os;
              os << "FSI/Solids: the solids '" << a.name << "' and '" << b.name
                 << "' overlap at t = 0 (the boundary node of '" << a.name
                 << "' at " << x[i] << " lies in '" << b.name
                 << "'); move one of them";
              throw InputError(os.str());
            }
      };
      for (unsigned int i = 0; i < solids.size(); ++i)
        for (unsigned int j = i + 1; j < solids.size(); ++j)
          {
            const SolidData &a = *solids[i], &b = *solids[j];
            // a group's copies do not overlap by their placement
            if ((a.group >= 0 && a.group == b.group)
                || boxes[i].get_neighbor_type(boxes[j])
                     == NeighborType::not_neighbors)
              continue;
            in_other(a, b);
            in_other(b, a);
          }
    }

    template class FSIProblem<2>;
    template class FSIProblem<3>;
  } // namespace fsi
} // namespace ifem
