# The demo session: ADL 10 (the full sequence) for the thesis's subject #1, simulated with a fixed
# seed at build time, so nothing large is committed and it always matches the simulator.
set(INERTIALAB_DEMO_SEED 2012)
set(INERTIALAB_DEMO_DIR ${CMAKE_BINARY_DIR}/demo-session PARENT_SCOPE)
set(demo_dir ${CMAKE_BINARY_DIR}/demo-session)
add_custom_command(
  OUTPUT ${demo_dir}/session.json
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${demo_dir}
  COMMAND inertialab-cli simulate --adl 10 --seed ${INERTIALAB_DEMO_SEED} -o ${demo_dir}
  DEPENDS inertialab-cli
  COMMENT "Simulating the demo session (ADL 10, seed ${INERTIALAB_DEMO_SEED}) and, with the GUI, filming it"
  VERBATIM)
if(INERTIALAB_BUILD_GUI)
  # Its lab videos: 720p H.264 at 30 fps, the front camera 1.5 s and the side one 0.9 s before
  # the sensors (render-video's defaults). About three minutes on two cores.
  add_custom_command(
    OUTPUT ${demo_dir}/session.json
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render-demo-videos.sh $<TARGET_FILE:inertialab-cli>
            ${demo_dir}
    APPEND)
endif()
add_custom_target(demo_session ALL DEPENDS ${demo_dir}/session.json)
