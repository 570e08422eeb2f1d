# Runs the built squall program and checks exit statuses and messages.
# cmake -DSQUALL=<program> -DWORK=<scratch folder> -P cli_exit_codes.cmake
if(NOT SQUALL OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DSQUALL=... -DWORK=... -P cli_exit_codes.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/full")
file(WRITE "${WORK}/g.xyz" "1\n3 2\n0 1 2 0 1 2\n0 0 0 1 1 1\n")
file(WRITE "${WORK}/full/keep.txt" "mine\n")
file(WRITE "${WORK}/case.toml" "[grid]\nfile = \"g.xyz\"\n\n[flow]\nmach = 2.0\n"
     "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"wall\"\n"
     "[[boundary]]\nblock = 1\nface = \"jmax\"\ntype = \"farfield\"\n"
     "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"supersonic-inflow\"\n"
     "[[boundary]]\nblock = 1\nface = \"imax\"\ntype = \"supersonic-outflow\"\n")
file(WRITE "${WORK}/open.toml" "[grid]\nfile = \"g.xyz\"\n")
file(WRITE "${WORK}/bad.toml" "[grid]\nfile = \"g.xyz\"\n\n[numerics]\norder = 4\n")
file(WRITE "${WORK}/bad_method.toml" "[grid]\nfile = \"g.xyz\"\n\n[numerics]\nsteady_method = \"gmres\"\n")
file(WRITE "${WORK}/bad_pc.toml" "[grid]\nfile = \"g.xyz\"\n\n[numerics]\nsteady_method = \"newton-krylov\"\nnk_preconditioner = \"ilu\"\n")
file(WRITE "${WORK}/nk.toml" "[grid]\nfile = \"g.xyz\"\n\n[flow]\nmach = 2.0\n"
     "[numerics]\nsteady_method = \"newton-krylov\"\nnk_preconditioner = \"roe-ilu\"\n"
     "[[boundary]]\nblock = 1\nface = \"jmin\"\ntype = \"wall\"\n"
     "[[boundary]]\nblock = 1\nface = \"jmax\"\ntype = \"farfield\"\n"
     "[[boundary]]\nblock = 1\nface = \"imin\"\ntype = \"supersonic-inflow\"\n"
     "[[boundary]]\nblock = 1\nface = \"imax\"\ntype = \"supersonic-outflow\"\n")

set(failures 0)
include("${CMAKE_CURRENT_LIST_DIR}/expect_status.cmake")

expect(0 "usage:" --help)
expect(0 "squall [0-9]" --version)
expect(2 "unknown command frobnicate" frobnicate)
expect(2 "usage:")
expect(2 "missing\\.toml: case file not found" check missing.toml)
expect(0 "ok: case\\.toml is a valid case" check case.toml)
expect(2 "bad\\.toml:5: \\[numerics\\] order = 4: expected 1, 2 or 3" check bad.toml)
expect(2 "bad_method\\.toml:5: \\[numerics\\] steady_method = \"gmres\": expected \"lusgs\" or \"newton-krylov\"" check bad_method.toml)
expect(2 "bad_pc\\.toml:6: \\[numerics\\] nk_preconditioner = \"ilu\": expected \"lusgs\", \"roe-ilu\" or \"roe-sgs\"" check bad_pc.toml)
expect(0 "nk_preconditioner = \"roe-ilu\"\n  nk_sweeps = 1  # default" check nk.toml)
expect(2 "full: the output folder exists and is not empty" run case.toml --out full)
expect(0 "CL" run case.toml --out full --force)
expect(2 "face imin, cells j 1\\.\\.1 \\(1 faces\\): neither covered by a boundary patch" run open.toml --out open)
expect(0 "" list)
if(NOT EXISTS "${WORK}/full/keep.txt")
  message(SEND_ERROR "a refused run removed a file of the user")
endif()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} command-line checks failed")
endif()
