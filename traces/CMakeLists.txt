# bumpsim_traces: what the pipeline can be watched with (docs/traces.md, docs/replay.md): the
# trace tap and its recorder, VCD waveforms through sc_trace, Perfetto and .stl writers, the
# per-fragment CSV, the fragment record and the recorded stream as a fragment source (replay).
# Analysis scripts are in analysis/.
add_library(bumpsim_traces STATIC
  trace_tap.cpp       # the tap interface, fan-out, recorder
  trace_vcd.cpp       # VCD waveforms, written from the recorded events
  trace_writers.cpp   # Perfetto JSON and .stl
  fragment_csv.cpp    # --fragments-csv
  fragment_record.cpp # --record-fragments and the replay source
)
target_include_directories(bumpsim_traces PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_traces PUBLIC bumpsim_tlm bumpsim_config)
