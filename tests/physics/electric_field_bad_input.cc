// Bad input of the electric field stops with an InputError that names the
// entry: an electrode id that is not on the mesh (collective, checked by
// solve()), negative conductivity or permittivity, AC with Frequency 0, a
// malformed, repeated or phased (DC) electrode, no electrode at all, a
// point outside the mesh. Also the Re-solve interval's steps and a valid AC
// field (uniform medium: phi = V e^{j 30 deg} (1 - x)).
#include <ifem/base/exceptions.h>
#include <ifem/physics/electric_field.h>

#include <deal.II/fe/mapping_q.h>

#include <functional>
#include <iostream>

#include "../tests.h"
#include "common.h"

using namespace dealii;
using namespace ifem::physics;

// Runs @p f, which must throw an InputError whose message contains every
// string of @p expected.
void
expect_input_error(const std::string              &what,
                   const std::function<void()>    &f,
                   const std::vector<std::string> &expected)
{
  try
    {
      f();
      ifem_tests::check(what + ": no InputError", false);
    }
  catch (const ifem::InputError &e)
    {
      const std::string message = e.what();
      if (physics_tests::is_root())
        std::cout << what << ": " << message << "\n";
      for (const auto &s : expected)
        ifem_tests::check(what + ": the message names '" + s + "'",
                          message.find(s) != std::string::npos);
    }
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      const auto tria
        = physics_tests::make_mesh<2>("hyper_cube", "0 : 1 : true", 3);
      const MappingQ<2> mapping(1);
      const auto        solve = [&](const std::string &entries) {
        ElectricField<2> field(*tria,
                               mapping,
                               physics_tests::field_parameters(entries));
        field.solve();
      };
      const std::string electrodes = "\nset Electrodes = 0 : 1, 1 : 0";

      expect_input_error("electrode not on the mesh",
                         [&]() { solve("set Electrodes = 0 : 1, 7 : 0"); },
                         {"Electric field/Electrodes",
                          "boundary id 7",
                          "not on the mesh"});
      expect_input_error("negative conductivity",
                         [&]() { solve("set Conductivity = -1" + electrodes); },
                         {"Electric field/Conductivity", "negative"});
      expect_input_error("negative permittivity",
                         [&]() { solve("set Permittivity = -1" + electrodes); },
                         {"Electric field/Permittivity", "negative"});
      expect_input_error("AC with frequency 0",
                         [&]() {
                           solve("set Mode = ac\nset Frequency = 0"
                                 + electrodes);
                         },
                         {"Electric field/Frequency", "Mode = ac"});
      expect_input_error("DC with no conductivity",
                         [&]() { solve("set Conductivity = 0" + electrodes); },
                         {"Electric field/Conductivity", "Mode = dc"});
      expect_input_error("malformed electrode",
                         [&]() { solve("set Electrodes = 0 : one"); },
                         {"Electric field/Electrodes", "'0 : one'"});
      expect_input_error("repeated electrode",
                         [&]() { solve("set Electrodes = 0 : 1, 0 : 0"); },
                         {"Electric field/Electrodes", "given twice"});
      expect_input_error("phase in DC",
                         [&]() { solve("set Electrodes = 0 : 1 : 30"); },
                         {"Electric field/Electrodes", "Mode = dc"});
      expect_input_error("no electrode",
                         [&]() { solve(""); },
                         {"Electric field/Electrodes", "empty"});
      expect_input_error(
        "point outside the mesh",
        [&]() {
          ElectricField<2> field(*tria,
                                 mapping,
                                 physics_tests::field_parameters(
                                   electrodes.substr(1)));
          field.solve();
          field.evaluate({Point<2>(0.5, 0.5), Point<2>(1.5, 0.5)});
        },
        {"Electric field", "(1.5, 0.5)", "outside the mesh"});

      const auto every_3
        = physics_tests::field_parameters("set Re-solve interval = 3");
      const auto once = physics_tests::field_parameters("");
      ifem_tests::check("Re-solve interval = 3: steps 0, 3, 6",
                        every_3.resolve_due(0) && !every_3.resolve_due(1)
                          && !every_3.resolve_due(2) && every_3.resolve_due(3)
                          && every_3.resolve_due(6));
      ifem_tests::check("Re-solve interval = 0: step 0 only",
                        once.resolve_due(0) && !once.resolve_due(1)
                          && !once.resolve_due(3));

      // The same entries without the fault run.
      ElectricField<2> field(*tria,
                             mapping,
                             physics_tests::field_parameters(
                               "set Mode = ac\nset Frequency = 1e3\n"
                               "set Permittivity = 1e-9\n"
                               "set Electrodes = 0 : 1 : 30, 1 : 0"));
      field.solve();
      const auto v = field.evaluate({Point<2>(0.5, 0.5)});
      ifem_tests::check_close("valid AC: phi_re at the centre",
                              v[0].phi_re,
                              0.5 * std::cos(M_PI / 6.),
                              1e-9);
      ifem_tests::check_close("valid AC: phi_im at the centre",
                              v[0].phi_im,
                              0.5 * std::sin(M_PI / 6.),
                              1e-9);
    }
  catch (const std::exception &e)
    {
      std::cerr << "exception: " << e.what() << std::endl;
      return 1;
    }
  return ifem_tests::exit_code();
}
