## Tests of the FSI scenes (prm/settling_disc.prm, prm/valve_pulsatile.prm,
## prm/turek_hron_fsi*.prm); doc/fsi_scenes.md has the full runs.

# Settling disc: the body-fitted reference in the disc's frame (level 3,
# ~5 s) is within 1 % of Faxen's wall-corrected Stokes drag, and gives its
# own D/U = 21.874 mu (-0.41 %) to 1e-3; levels 2, 4, 5 (label benchmark,
# doc/fsi_scenes.md): 21.522, 21.947, 21.961 ...
ifem_add_test(NAME scenes_settling_frame SOURCE settling_disc.cc
  COMPONENTS fsi
  ARGS frame ${CMAKE_SOURCE_DIR}/prm/settling_disc_frame.prm 0.01
    --expect-drag 21.874:1e-3)
foreach(_level_drag 2:21.522:0.03 4:21.947:0.01 5:21.961:0.01)
  string(REPLACE ":" ";" _l ${_level_drag})
  list(GET _l 0 _level)
  list(GET _l 1 _drag)
  list(GET _l 2 _faxen)
  ifem_add_test(NAME scenes_settling_frame_level${_level} SOURCE settling_disc.cc
    COMPONENTS fsi PROGRAM scenes_settling_frame LABELS benchmark TIMEOUT 3600
    ARGS frame ${CMAKE_SOURCE_DIR}/prm/settling_disc_frame.prm ${_faxen}
      --set "Mesh/Global refinements=${_level}" --expect-drag ${_drag}:1e-3)
endforeach()
# ... and the IFEM disc, on a coarse mesh (8 fluid cells per diameter,
# dt 0.005, to t = 0.2). Its settling velocity U(0.2) is this set-up's own
# value 7.018e-3 within 1 %; what that value rests on: it is 21.5 % below
# Faxen's terminal velocity (checked: within 25 %; the kernel's smearing
# widens the disc, the error falls with h, doc/fsi_scenes.md), terminal
# (changed by < 3 % over the last 20 % of the run), area kept to 1e-3; a
# disc at rest or one that falls freely fails ...
ifem_add_test(NAME scenes_settling_disc SOURCE settling_disc.cc
  COMPONENTS fsi
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.25
    --set "Mesh/Local refinement boxes=0, 0.45 : 0.4, 0.75 : 1"
    --set "disc/Mesh/Global refinements=2"
    --set "Time stepping/Time step=0.005" --expect 0.2=7.018e-3:0.01)
# ... and the same disc rigid (FSI/Rigid solids; doc/fsi.md, "Rigid
# solids"): terminal from t = 0.04 on, U(0.2) = 7.127e-3 (its own value, 1 %)
# and within 3 % of the elastic disc's 7.018e-3 above, which still creeps
# (8 and 16 cells per diameter differ by ~10 %); constant to 1e-3 over the
# last 20 %; the area exact to 1e-12 ...
ifem_add_test(NAME scenes_settling_disc_rigid SOURCE settling_disc.cc
  COMPONENTS fsi PROGRAM scenes_settling_disc
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.25
    --set "Mesh/Local refinement boxes=0, 0.45 : 0.4, 0.75 : 1"
    --set "disc/Mesh/Global refinements=2"
    --set "Time stepping/Time step=0.005" --set "FSI/Rigid solids=disc"
    --expect 0.2=7.018e-3:0.03 --expect 0.2=7.127e-3:0.01
    --terminal 1e-3 --area 1e-12)
# ... and rigid at the scene's mesh (16 cells per diameter, dt 0.002; label
# benchmark, 25 steps): terminal U(0.05) = 8.017e-3, -0.4 % from the elastic
# disc's U(0.2) = 8.051e-3 of the table below ...
ifem_add_test(NAME scenes_settling_disc_rigid_fine SOURCE settling_disc.cc
  COMPONENTS fsi PROGRAM scenes_settling_disc LABELS benchmark TIMEOUT 3600
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.11
    --set "FSI/Rigid solids=disc" --set "Time stepping/End time=0.05"
    --expect 0.05=8.017e-3:0.01 --terminal 1e-3 --area 1e-12)
# ... and the table of doc/fsi_scenes.md (label benchmark, dt 0.002): 8
# cells per diameter, U(0.1) = 7.685e-3, U(0.2) = 7.313e-3 (-18.2 % from
# Faxen) ...
ifem_add_test(NAME scenes_settling_disc_8 SOURCE settling_disc.cc
  COMPONENTS fsi PROGRAM scenes_settling_disc LABELS benchmark TIMEOUT 1800
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.25
    --set "Mesh/Local refinement boxes=0, 0.45 : 0.4, 0.75 : 1"
    --set "disc/Mesh/Global refinements=2"
    --expect 0.1=7.685e-3:0.01 --expect 0.2=7.313e-3:0.01)
# ... 16 (the scene's mesh): U(0.1) = 8.225e-3, U(0.2) = 8.051e-3 (-9.9 %) ...
ifem_add_test(NAME scenes_settling_disc_fine SOURCE settling_disc.cc
  COMPONENTS fsi PROGRAM scenes_settling_disc LABELS benchmark TIMEOUT 3600
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.11
    --expect 0.1=8.225e-3:0.01 --expect 0.2=8.051e-3:0.01)
# ... and 32, to t = 0.1: U(0.1) = 8.555e-3 (-4.3 %; still settling from
# the overshoot, so the terminal band is 5 % here).
ifem_add_test(NAME scenes_settling_disc_32 SOURCE settling_disc.cc
  COMPONENTS fsi PROGRAM scenes_settling_disc LABELS benchmark TIMEOUT 7200
  ARGS ifem ${CMAKE_SOURCE_DIR}/prm/settling_disc.prm 0.06
    --set "Mesh/Local refinement boxes=0, 0.45 : 0.4, 0.75 : 3"
    --set "disc/Mesh/Global refinements=4"
    --set "Time stepping/End time=0.1"
    --expect 0.1=8.555e-3:0.01 --terminal 0.05)

# The pulsatile valve, 2d, the scene's mesh, the first 0.2 s: bounded, bends
# downstream; 1 and 2 ranks compare with the same stored output.
foreach(_np 1 2)
  ifem_add_test(NAME scenes_valve SOURCE valve.cc COMPONENTS fsi
    MPI ${_np} ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm
    NUMDIFF_REL 1e-6 NUMDIFF_ABS 1e-12)
endforeach()

# The disc in the cavity: its area change is the boundary flux of its nodal
# velocity, split into the fluid's divergence and the kernel's interpolation
# error (where the area goes, doc/fsi.md). Here the identity on the coarse
# regression set-up (32x32, 20 steps of 0.05); the full turn is
# `disc_area_budget prm/disc_in_cavity.prm` by hand (doc/reproduce.md).
ifem_add_test(NAME scenes_disc_area_budget SOURCE disc_area_budget.cc
  COMPONENTS fsi
  ARGS ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm --every 5
    --set "Mesh/Global refinements=5" --set "disc/Mesh/Global refinements=3"
    --set "Time stepping/Time step=0.05" --set "Time stepping/End time=1"
    --set "Output/Output directory=output-budget"
    --set "Output/Write fields=false")

# The pulsatile valve, the whole scene (label benchmark; doc/fsi_scenes.md,
# section 2; tests/fsi/run_checks.cc): 2d, 2000 steps to t = 2: tip ux
# peaks at 15.4 mm at t = 0.62, in the second cycle at 12.5 mm at t = 1.7,
# the area within 0.77 % (max abs(dV/V) 7.72e-3 at t = 0.56) ...
set(_checks ${CMAKE_SOURCE_DIR}/tests/fsi/run_checks.cc)
ifem_add_test(NAME scenes_valve_pulsatile SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm
    --set "Output/Write fields=false" --end 2
    --max tip_ux=15.4e-3:0.2e-3:0:1 --time-of-max tip_ux=0.62:0.01:0:1
    --max tip_ux=12.5e-3:0.2e-3:1:2 --time-of-max tip_ux=1.7:0.02:1:2
    --max-abs sheet_volume_change=7.72e-3:0.2e-3)
# ... the mesh check, fluid level 4 to t = 1: first peak 14.7 mm at t =
# 0.57, tip ux -2.6 mm at t = 1, the area within 0.62 % ...
ifem_add_test(NAME scenes_valve_pulsatile_level4 SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm
    --set "Mesh/Global refinements=4" --set "Time stepping/End time=1"
    --set "Output/Write fields=false"
    --set "Output/Output directory=output-valve-level4" --end 1
    --max tip_ux=14.7e-3:0.2e-3:0:1 --time-of-max tip_ux=0.57:0.01:0:1
    --check tip_ux=-2.6e-3:0.2e-3 --max-abs sheet_volume_change=6.2e-3:0.2e-3)
# ... the implicit coupling with nu_s = 0.45 (section 3): tip ux max
# 14.3 mm at t = 0.6, the area within 0.17 %; with a rubber (G = 0.69 MPa):
# 0.139 mm at t = 0.5, the area within 4e-6 ...
set(_implicit --set "FSI/Coupling scheme=implicit"
  --set "sheet/Solid/Poisson ratio=0.45" --set "Time stepping/End time=1"
  --set "Output/Write fields=false" --end 1)
ifem_add_test(NAME scenes_valve_pulsatile_implicit SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm ${_implicit}
    --set "Output/Output directory=output-valve-implicit"
    --max tip_ux=14.3e-3:0.2e-3:0:1 --time-of-max tip_ux=0.6:0.01:0:1
    --max-abs sheet_volume_change=1.7e-3:0.1e-3)
ifem_add_test(NAME scenes_valve_pulsatile_rubber SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile.prm ${_implicit}
    --set "sheet/Solid/Shear modulus=0.69e6"
    --set "Output/Output directory=output-valve-rubber"
    --max tip_ux=0.139e-3:0.004e-3:0:1 --time-of-max tip_ux=0.5:0.01:0:1
    --below sheet_volume_change=4e-6)
# ... and 3d (prm/valve_pulsatile_3d.prm, 300 steps to t = 0.6): tip ux
# 14.3 mm at t = 0.5 and 15.2 mm at t = 0.6 (uy -6.2 mm), the area within
# 0.34 %.
ifem_add_test(NAME scenes_valve_pulsatile_3d SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 7200
  ARGS ${CMAKE_SOURCE_DIR}/prm/valve_pulsatile_3d.prm
    --set "Output/Write fields=false" --end 0.6
    --max tip_ux=14.3e-3:0.2e-3:0.499:0.501 --check tip_ux=15.2e-3:0.2e-3
    --check tip_uy=-6.2e-3:0.2e-3 --max-abs sheet_volume_change=3.4e-3:0.2e-3)

# The disc in the cavity over one turn (label benchmark; doc/fsi.md, "Area
# and path over one turn"): the centroid's first full turn about the
# primary vortex centre (0.6172, 0.7344) at t = 6.76, 7.10, 7.22 and max
# |dV/V| over it 1.32e-2, 7.21e-3, 3.37e-3 at 16x16 (dt 0.02, disc 80
# cells), 32x32 (dt 0.01, 320 cells) and with the .prm as shipped (64x64,
# dt 0.005, 1280 cells; README's 0.34 %).
set(_disc ${CMAKE_SOURCE_DIR}/prm/disc_in_cavity.prm
  --set "Output/Write fields=false")
ifem_add_test(NAME scenes_disc_turn_16 SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${_disc} --set "Mesh/Global refinements=4"
    --set "disc/Mesh/Global refinements=2" --set "Time stepping/Time step=0.02"
    --set "Time stepping/End time=7.4"
    --set "Output/Output directory=output-disc-turn-16" --end 7.4
    --turn disc=0.6172:0.7344:6.76:0.03
    --max-abs disc_volume_change=1.32e-2:0.03e-2:0:6.76)
ifem_add_test(NAME scenes_disc_turn_32 SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 3600
  ARGS ${_disc} --set "Mesh/Global refinements=5"
    --set "disc/Mesh/Global refinements=3" --set "Time stepping/Time step=0.01"
    --set "Time stepping/End time=7.4"
    --set "Output/Output directory=output-disc-turn-32" --end 7.4
    --turn disc=0.6172:0.7344:7.10:0.02
    --max-abs disc_volume_change=7.21e-3:0.15e-3:0:7.10)
ifem_add_test(NAME scenes_disc_turn SOURCE ${_checks}
  COMPONENTS fsi PROGRAM fsi_run_checks LABELS benchmark TIMEOUT 7200
  ARGS ${_disc} --end 7.5
    --turn disc=0.6172:0.7344:7.22:0.02
    --max-abs disc_volume_change=3.37e-3:0.07e-3:0:7.22)

# The Evans-Fung red blood cell mesh (Mesh/Grid generator = evans_fung),
# 2d and 3d: boundary vertices on the shape to round-off at every level,
# the Q1 area / volume converging at order 2 to the closed form.
ifem_add_test(NAME scenes_evans_fung_mesh SOURCE evans_fung_mesh.cc
  COMPONENTS base)

# The vessel scenes' meshes (Mesh/Grid generator = contraction, crescent,
# capillary): the walls and the crescent's boundary on the shape to
# round-off at every level, the Q1 area (volume) converging at order 2 to
# the closed forms, the crescent's area the Evans-Fung cell's.
ifem_add_test(NAME scenes_vessel_mesh SOURCE vessel_mesh.cc COMPONENTS base)

# A deformable cell in simple shear (prm/cell_in_shear.prm; doc/blood_scenes.md,
# "A deformable cell in simple shear"): the Taylor deformation D and the
# inclination over the last quarter of the run against small-deformation
# theory, D -> Ca (2d), (5/4) Ca (3d), 45 degrees, within 5 % and 3
# degrees. Coarse (9 fluid cells per diameter, the disc 320 cells, dt
# 3.2e-3 to the strain gammadot t = 1, 40 steps, ~10 s): D = 0.02432
# (-2.7 %), inclination 44.6 degrees; D its own value to 1e-3 ...
ifem_add_test(NAME scenes_cell_in_shear_coarse SOURCE cell_in_shear.cc
  COMPONENTS fsi PROGRAM scenes_cell_in_shear
  ARGS ${CMAKE_SOURCE_DIR}/prm/cell_in_shear.prm
    --set "Output/Write fields=false"
    --set "Output/Output directory=output-cell-in-shear-coarse"
    --set "Mesh/Local refinement boxes=15, 15 : 25, 25 : 2"
    --set "cell/Mesh/Global refinements=3"
    --set "Time stepping/End time=0.128" --expect 0.02432:1e-3)
# ... and the .prm as shipped (label benchmark; 18 cells per diameter, the
# disc 1280 cells, to gammadot t = 4, 160 steps, 2-4 min): D = 0.02486
# (-0.55 %), inclination 44.3 degrees ...
ifem_add_test(NAME scenes_cell_in_shear SOURCE cell_in_shear.cc
  COMPONENTS fsi LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/cell_in_shear.prm
    --set "Output/Write fields=false" --expect 0.02486:1e-3)
# ... and 3d (prm/cell_in_shear_3d.prm, label benchmark: 7.5 fluid cells
# per diameter, the sphere 448 cells, dt 1 / (10 gammadot), 15 steps to
# gammadot t = 1.5, MUMPS, ~4 min, 1.7 GB): D within 5 % of (5/4) Ca, 45 +- 3
# degrees. It fails: D = 0.04534 (+45 %), 41.8 degrees (doc/blood_scenes.md,
# section 1, "3d").
ifem_add_test(NAME scenes_cell_in_shear_3d SOURCE cell_in_shear.cc
  COMPONENTS fsi PROGRAM scenes_cell_in_shear LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/cell_in_shear_3d.prm
    --set "Output/Write fields=false")


# A four-cell aggregate in shear (prm/rbc_aggregate_shear.prm;
# doc/blood_scenes.md, "A four-cell aggregate in shear"): the .prm's pair
# potential integrated over a flat membrane has the minimum gap 0.49 um and
# the depth 3e-3 pN/um of Zhang, Johnson & Popel's membrane potential (to
# 1e-3) ...
ifem_add_test(NAME scenes_rbc_aggregate_potential SOURCE rbc_aggregate.cc
  COMPONENTS fsi PROGRAM scenes_rbc_aggregate
  ARGS ${CMAKE_SOURCE_DIR}/prm/rbc_aggregate_shear.prm --potential-only 1)
# ... and the outcome of the paper's Fig. 12 with the .prm as shipped (h =
# 0.3125 um in the band, the cells 1280 Q1 cells each, the fe kernel,
# whose support does not bridge the 0.49 um gap; label benchmark), over the strain window 6 <= gammadot t <= 10 (the
# resolved rouleau turns slowly and splits only after strain 7.75, then
# closes up again while its cells slide): one cluster throughout at
# gammadot = 0.25 1/s, at least three at some step at 3 1/s, the paper's
# dispersal (doc/blood_scenes.md section 2).
set(_aggregate ${CMAKE_SOURCE_DIR}/prm/rbc_aggregate_shear.prm --strain 10
  --window-from 6 --every 0.25 --set "Output/Write fields=false")
ifem_add_test(NAME scenes_rbc_aggregate_0.25 SOURCE rbc_aggregate.cc
  COMPONENTS fsi PROGRAM scenes_rbc_aggregate LABELS benchmark TIMEOUT 21600
  ARGS ${_aggregate} --rate 0.25 --clusters 1
    --set "Output/Output directory=output-rbc-aggregate-0.25")
ifem_add_test(NAME scenes_rbc_aggregate_3 SOURCE rbc_aggregate.cc
  COMPONENTS fsi PROGRAM scenes_rbc_aggregate LABELS benchmark TIMEOUT 7200
  ARGS ${_aggregate} --rate 3 --min-clusters 3
    --set "Output/Output directory=output-rbc-aggregate-3")

# The effective viscosity of a suspension against the shear rate
# (prm/rbc_suspension_shear.prm, the paper's Fig. 13; doc/blood_scenes.md,
# "A red blood cell suspension in shear"; label benchmark, ~9 h for all runs): 24
# Evans-Fung cells at 40 % area fraction, packed with seed 1, run to the
# strain 6 at each rate, with and without the Morse potential; mu_eff
# averaged over the strains 2-6 (each run appends a line to
# rbc_suspension.csv). Then the shape of Fig. 13 with the potential: mu_eff
# falls with the rate, the drop from 0.5 to 3 1/s is at least half the drop
# from 0.125 to 24 1/s, and at 24 1/s mu_eff is within 5 % of the run
# without the potential.
set(_suspension_csv ${CMAKE_CURRENT_BINARY_DIR}/rbc_suspension.csv)
foreach(_rate 0.125 0.25 0.5 1 3 6 24)
  foreach(_potential with without)
    set(_flag)
    if(_potential STREQUAL "without")
      set(_flag --no-potential 1)
    endif()
    ifem_add_test(NAME scenes_rbc_suspension_${_rate}_${_potential}
      SOURCE rbc_suspension.cc COMPONENTS fsi PROGRAM scenes_rbc_suspension
      LABELS benchmark TIMEOUT 36000
      ARGS ${CMAKE_SOURCE_DIR}/prm/rbc_suspension_shear.prm --rate ${_rate}
        ${_flag} --result ${_suspension_csv}
        --set "Output/Write fields=false"
        --set "Output/Output directory=output-rbc-suspension-${_rate}-${_potential}")
    set_tests_properties(scenes_rbc_suspension_${_rate}_${_potential}
      PROPERTIES FIXTURES_SETUP scenes_rbc_suspension_runs)
  endforeach()
endforeach()
ifem_add_test(NAME scenes_rbc_suspension_curve SOURCE rbc_suspension.cc
  COMPONENTS fsi PROGRAM scenes_rbc_suspension LABELS benchmark
  ARGS --check ${_suspension_csv})
set_tests_properties(scenes_rbc_suspension_curve PROPERTIES
  FIXTURES_REQUIRED scenes_rbc_suspension_runs)

# Normal and sickle cells through a contraction (prm/rbc_contraction.prm,
# prm/rbc_contraction_sickle.prm; doc/blood_scenes.md, section 3): every
# normal cell's centroid passes the throat within the run, and the sickle
# case's mean flow rate over the last quarter of the run is below half the
# normal case's (label benchmark, ~10 min): the pair of normal cells jams
# the taper for ~2 s and passes at t = 5.0 and 5.27 s, the ratio is 0.15
# (doc/blood_scenes.md, section 3).
ifem_add_test(NAME scenes_rbc_contraction SOURCE rbc_contraction.cc
  COMPONENTS fsi LABELS benchmark TIMEOUT 7200
  ARGS ${CMAKE_SOURCE_DIR}/prm/rbc_contraction.prm
    --sickle ${CMAKE_SOURCE_DIR}/prm/rbc_contraction_sickle.prm
    --set "Output/Write fields=false")

# A cell squeezing through a capillary (prm/rbc_capillary_3d.prm;
# doc/blood_scenes.md, section 5), coarse: the fluid one level coarser
# outside the throat (17820 DoFs), the shell's 96 cells, dt = 8e-4, to
# t = 0.066 (~6 min): the cell enters the throat, the driving pressure
# there rises to at least 1.3 times its value with the cell in the wide
# tube, and the cell's volume (inside its outer surface: cavity and
# membrane) stays within 1 %. The scene's own mesh, through the whole
# throat, is the benchmark scenes_rbc_capillary_3d.
ifem_add_test(NAME scenes_rbc_capillary SOURCE rbc_capillary.cc
  COMPONENTS fsi TIMEOUT 1800
  ARGS ${CMAKE_SOURCE_DIR}/prm/rbc_capillary_3d.prm
    --set "Mesh/Global refinements=1"
    --set "Mesh/Local refinement boxes=10, -4, -4 : 32, 4, 4 : 1"
    --set "cell/Mesh/Global refinements=0"
    --set "Time stepping/Time step=8e-4"
    --set "Time stepping/End time=0.066"
    --set "Output/Write fields=false"
    --set "Output/Output directory=output-rbc-capillary-coarse")
ifem_add_test(NAME scenes_rbc_capillary_3d SOURCE rbc_capillary.cc
  COMPONENTS fsi PROGRAM scenes_rbc_capillary LABELS benchmark TIMEOUT 7200
  ARGS ${CMAKE_SOURCE_DIR}/prm/rbc_capillary_3d.prm --pass 1
    --set "Output/Write fields=false")

# The nanotube assembly (prm/cnt_assembly_rectangular*.prm, the paper's
# Fig. 26; doc/electrokinetics.md, "The nanotube assembly"): four rigid
# rods between rectangular pads, AC and then DC, to t = 10 ms: the rods'
# order parameter against the local field exceeds 0.8 under AC, and more
# rods lie on an electrode (within 0.3 um of exactly one) under DC than
# under AC.
ifem_add_test(NAME scenes_cnt_assembly SOURCE cnt_assembly.cc
  COMPONENTS fsi LABELS benchmark TIMEOUT 3600
  ARGS ${CMAKE_SOURCE_DIR}/prm/cnt_assembly_rectangular.prm
    ${CMAKE_SOURCE_DIR}/prm/cnt_assembly_rectangular_dc.prm
    --set "Output/Write fields=false"
    --set "Output/Output directory=output-cnt-assembly")
