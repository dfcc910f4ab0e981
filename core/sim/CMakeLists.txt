# The 2D physics simulator: world, actors, experiments, matches, recorder, ground truth.
skillscope_library(sim
  approaches.cpp
  ball_approach.cpp
  ball_dynamics.cpp
  box2d_bodies.cpp
  episode_runner.cpp
  experiment.cpp
  judging.cpp
  ground_truth.cpp
  kick_policy.cpp
  match/match_referee.cpp
  match/ball_placement.cpp
  match/crash_watch.cpp
  match/match_runner.cpp
  match/maneuver_tracker.cpp
  match/match_truth.cpp
  match/team_controller.cpp
  match/team_play.cpp
  match/formation_eleven.cpp
  motion_controller.cpp
  random.cpp
  rollout/play_rollout.cpp
  rollout/possession_judge.cpp
  rollout/rollout.cpp
  rollout/rollout_batch.cpp
  rollout/rollout_judge.cpp
  sim_config_check.cpp
  sim_config_io.cpp
  referee_message.cpp
  sim_recorder.cpp
  sim_world.cpp
  skill_actor.cpp
  tables.cpp
  taker_actor.cpp
  teammate_actor.cpp
  vision_cameras.cpp
  PRIVATE_HEADERS box2d_bodies.h rollout/play_rollout.h)
# Box2D 2.4 (Debian libbox2d-dev): linked by this library alone; its headers stay inside
# core/sim's .cpp files and the private box2d_bodies.h.
find_package(box2d 2.4 REQUIRED)
target_link_libraries(skillscope_sim PUBLIC skillscope::skills skillscope::world skillscope::log
                      skillscope::motion skillscope::common nlohmann_json::nlohmann_json
                      Threads::Threads
                      PRIVATE box2d::box2d)
