# The M 0.9 SST built-in cases and the subsonic SST grid through the built program: listed,
# valid (30 blocks, 92 416 cells), a bad regime refused naming the option, and a few
# steady iterations and gust steps of the one-minus-cosine case run to a summary; the
# flexible case listed and valid, and one gust step of it with its six plate modes on
# the SST grid (the deformed grid valid, the q columns in history.csv).
# cmake -DSQUALL=<program> -DWORK=<scratch folder> -P sst_subsonic_cases.cmake
if(NOT SQUALL OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DSQUALL=... -DWORK=... -P sst_subsonic_cases.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
# the built-in one-minus-cosine case, cut to 5 steady iterations and 2 gust steps
file(WRITE "${WORK}/short.toml"
     "[grid]\ngenerator = \"sst level=coarse regime=subsonic\"\nmeters_per_unit = 2.754\n"
     "[reference]\nlength = 1.0\narea = 0.66715\nmoment_center = [2.9315, 0.0, 0.0]\n"
     "[flow]\nmach = 0.9\nalpha_deg = 2.0\naltitude_m = 8000.0\n"
     "[numerics]\ncfl = 50.0\niterations = 5\nresidual_drop = 6.0\n"
     "[unsteady]\ndt = 0.2\nsteps = 2\nsubiterations = 2\n"
     "[gust]\ntype = \"one-minus-cosine\"\namplitude_fps = 66.0\ngradient_lengths = 12.5\nfront_x = 3.0\n"
     "[dynamics]\nmethod = \"direct\"\ndof = \"plunge\"\n[run]\nanalysis = \"unsteady\"\n")

# the flexible built-in case's [dynamics] and [dynamics.plate] on the short case, 1 step
file(READ "${WORK}/short.toml" flexible_case)
string(REPLACE "steps = 2" "steps = 1" flexible_case "${flexible_case}")
string(REPLACE "dof = \"plunge\"\n"
       "dof = \"modal\"\ndamping = 0.02\n[dynamics.plate]\nroot_chord = 1.542028\ntip_chord = 0.106517\nsemispan = 0.856935\nle_sweep_deg = 63.802755\nroot_le_x = 2.033406\nthickness_ratio = 0.03\nyoungs_modulus_pa = 71.7e9\npoisson = 0.33\ndensity_kg_m3 = 2810.0\nmodes = 6\n"
       flexible_case "${flexible_case}")
file(WRITE "${WORK}/flexible.toml" "${flexible_case}")

set(failures 0)
include("${CMAKE_CURRENT_LIST_DIR}/expect_status.cmake")

expect(0 "sst-m0p9-harmonic.*sst-m0p9-one-minus-cosine.*sst-m0p9-one-minus-cosine-flexible" list)
expect(0 "30 blocks, 92416 cells" check builtin:sst-m0p9-harmonic)
# their steady start is Newton-Krylov to 8 orders (LU-SGS stalls near 2 on this grid), and
# Eq. 11's mass comes from that start's CL0, not from a trim_cl default
expect(0 "residual_drop = 8\n  steady_method = \"newton-krylov\"" check builtin:sst-m0p9-one-minus-cosine)
expect(0 "trim_cl = \\(computed CL0\\)  # default" check builtin:sst-m0p9-harmonic)
expect(0 "30 blocks, 92416 cells" check builtin:sst-m0p9-one-minus-cosine)
expect(0 "30 blocks, 92416 cells" check builtin:sst-m0p9-one-minus-cosine-flexible)
expect(2 "regime = transonic: expected supersonic or subsonic" grid sst regime=transonic --out bad.xyz)
expect(0 "30 blocks, 92416 cells" grid sst level=coarse regime=subsonic --out sub.xyz)
expect(0 "" run short.toml --out short)
if(NOT EXISTS "${WORK}/short/summary.json" OR NOT EXISTS "${WORK}/short/history.csv")
  message(SEND_ERROR "run short.toml: no summary.json / history.csv")
  math(EXPR failures "${failures} + 1")
else()
  file(READ "${WORK}/short/summary.json" summary)
  if(NOT summary MATCHES "\"CL_peak\": *[0-9]")
    message(SEND_ERROR "run short.toml: summary.json has no finite CL_peak:\n${summary}")
    math(EXPR failures "${failures} + 1")
  endif()
endif()
expect(0 "elastic modes of the plate model: 6 modes, plate mass 879" run flexible.toml --out flexible)
if(NOT EXISTS "${WORK}/flexible/history.csv")
  message(SEND_ERROR "run flexible.toml: no history.csv")
  math(EXPR failures "${failures} + 1")
else()
  file(STRINGS "${WORK}/flexible/history.csv" header LIMIT_COUNT 1)
  if(NOT header STREQUAL "t,w_gust,z,zdot,alpha_motion,dn,CL,CD,CM,CN,CA,q1,q2,q3,q4,q5,q6,q7,q1dot,q2dot,q3dot,q4dot,q5dot,q6dot,q7dot")
    message(SEND_ERROR "run flexible.toml: history.csv header is ${header}")
    math(EXPR failures "${failures} + 1")
  endif()
endif()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} check(s) failed")
endif()
