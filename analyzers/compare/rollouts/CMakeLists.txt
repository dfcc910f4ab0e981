# Counterfactual rollouts of a comparison's divergent spans: span picking, the spans'
# frames read again, paired batches in the simulator (docs/compare.md, "Rollouts"). The
# command and the GUI's variant view call it alike.
skillscope_library(compare_rollouts span_rollouts.cpp)
target_link_libraries(skillscope_compare_rollouts PUBLIC skillscope::compare skillscope::sim skillscope::world
                                                  skillscope::skills skillscope::common)
