## Tests of the FSI scenes (prm/settling_disc.prm, prm/valve_pulsatile.prm,
## prm/turek_hron_fsi*.prm); doc/fsi_scenes.md has the full runs.

# Settling disc: the body-fitted reference in the disc's frame (level 3,
# ~5 s) is within 1 % of Faxen's wall-corrected Stokes drag ...
ifem_add_test(NAME scenes_settling_frame SOURCE settling_disc.cc
  COMPONENTS fsi
  ARGS frame ${CMAKE_SOURCE_DIR}/prm/settling_disc_frame.prm 0.01)
# ... and the IFEM disc, on a coarse mesh (8 fluid cells per diameter,
# dt 0.005, to t = 0.2), settles at Faxen's terminal velocity within 25 %
# (it is 18 % slow there: the kernel's smearing widens the disc; 10 % with
# 16 cells per diameter, doc/fsi_scenes.md) ...
ifem_add_test(NAME scenes_settling_disc SOURCE settling_disc.cc
  COMPONENTS fsi
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.25
    --set "Mesh/Local refinement boxes=0, 0.45 : 0.4, 0.75 : 1"
    --set "disc/Mesh/Global refinements=2"
    --set "Time stepping/Time step=0.005")
# ... and within 12 % with 16 cells per diameter (the scene's mesh).
ifem_add_test(NAME scenes_settling_disc_fine SOURCE settling_disc.cc
  COMPONENTS fsi LABELS benchmark
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.12)

# The pulsatile valve, 2d, the scene's mesh, the first 0.2 s: bounded, bends
# downstream; 1 and 2 ranks compare with the same stored output.
foreach(_np 1 2)
  ifem_add_test(NAME scenes_valve SOURCE valve.cc COMPONENTS fsi
    MPI ${_np} ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm
    NUMDIFF_REL 1e-6 NUMDIFF_ABS 1e-12)
endforeach()

# The disc in the cavity: its area change is the boundary flux of its nodal
# velocity, split into the fluid's divergence and the kernel's interpolation
# error (the diagnosis of issue 5's area target, doc/fsi.md). Here the
# identity on the coarse regression set-up (32x32, 20 steps of 0.05); the
# full turn is `disc_area_budget prm/disc_in_cavity.prm` by hand.
ifem_add_test(NAME scenes_disc_area_budget SOURCE disc_area_budget.cc
  COMPONENTS fsi
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm --every 5
    --set "Mesh/Global refinements=5" --set "disc/Mesh/Global refinements=3"
    --set "Time stepping/Time step=0.05" --set "Time stepping/End time=1"
    --set "Output/Output directory=output-budget"
    --set "Output/Write fields=false")
