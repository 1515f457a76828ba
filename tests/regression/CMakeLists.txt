# tests/regression: the output hashes of tests/regression/output_hashes.txt (docs/numeric_core.md,
# "Same answers"). CTest runs a subset that keeps the suite short on 2 cores: the unit commands
# (eval, rotate, shade: every algorithm x table width) and two frame slices (every table width x
# float / bit-accurate). The full grid (700 frames, ~5 minutes) is on demand:
#   /usr/bin/python3 tests/regression/output_hashes.py build/bumpsim tests/regression/output_hashes.txt --jobs 2
set(hash_slices
  "units|rotate"                          # eval, rotate, shade on the fixed inputs
  "fig11a_paper|run fig11a paper"
  "fig13_exact_angular|run fig13 exact-angular")
foreach(slice IN LISTS hash_slices)
  string(REPLACE "|" ";" parts "${slice}")
  list(GET parts 0 name)
  list(GET parts 1 only)
  add_test(NAME regression.hashes_${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output_hashes.py $<TARGET_FILE:bumpsim>
            ${CMAKE_CURRENT_SOURCE_DIR}/output_hashes.txt --jobs 1 --only "${only}")
  bumpsim_test_timeout(timeout 300)
  set_tests_properties(regression.hashes_${name} PROPERTIES TIMEOUT ${timeout} LABELS regression)
endforeach()
