# rfgo_eval draws its plots with scripts/rfgo_eval_plots.py (Debian's /usr/bin/python3 + matplotlib).
# The tool finds the script through RFGO_EVAL_PLOT_SCRIPT (environment), --plot-script, or this path.
if(TARGET rfgo_eval)
  target_compile_definitions(rfgo_eval PRIVATE
    RFGO_EVAL_PLOT_SCRIPT_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/rfgo_eval_plots.py")
  install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/rfgo_eval_plots.py DESTINATION ${RFGO_BIN_DESTINATION})
endif()
