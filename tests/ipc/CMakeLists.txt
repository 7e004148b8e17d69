# ipc tests: protocol codec, channel in one process, and across real processes via ipc_peer

# shared by the tests and the peer helper: the frame patterns both sides check
add_library(bondsim_ipc_test_support STATIC frame_pattern.cpp peer_process.cpp)
target_link_libraries(bondsim_ipc_test_support PUBLIC bondsim::ipc)
target_include_directories(bondsim_ipc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
bondsim_target_defaults(bondsim_ipc_test_support)

# the child process of the cross-process tests: a scripted simulator-side client
add_executable(ipc_peer ipc_peer.cpp)
target_link_libraries(ipc_peer PRIVATE bondsim_ipc_test_support)
bondsim_target_defaults(ipc_peer)

bondsim_add_gtest(ipc_tests
  SOURCES
    codec_test.cpp
    codec_fuzz_test.cpp
    channel_name_test.cpp
    channel_test.cpp
    channel_process_test.cpp
    stale_channel_test.cpp
    poisoned_channel_test.cpp
    channel_owner_test.cpp
    peer_test.cpp
    shape_check_test.cpp
  LIBS bondsim_ipc_test_support Threads::Threads
  LABELS ipc)
target_compile_definitions(ipc_tests PRIVATE IPC_PEER_PATH="$<TARGET_FILE:ipc_peer>")
add_dependencies(ipc_tests ipc_peer)

# the session layer (ViewerLink, SimulatorLink, FramePacer): a fake scene shared by the tests
# and two helper processes, a fake viewer and a fake simulator
add_library(bondsim_ipc_link_test_support STATIC fake_scene.cpp)
target_link_libraries(bondsim_ipc_link_test_support PUBLIC bondsim_ipc_test_support)
bondsim_target_defaults(bondsim_ipc_link_test_support)

add_executable(link_viewer link_viewer.cpp)
target_link_libraries(link_viewer PRIVATE bondsim_ipc_link_test_support)
bondsim_target_defaults(link_viewer)

add_executable(link_simulator link_simulator.cpp)
target_link_libraries(link_simulator PRIVATE bondsim_ipc_link_test_support)
bondsim_target_defaults(link_simulator)

bondsim_add_gtest(ipc_link_tests
  SOURCES
    link_binding_test.cpp
    pacing_test.cpp
    link_viewer_errors_test.cpp
    link_simulator_errors_test.cpp
    link_session_test.cpp
    pacer_session_pacing_test.cpp
    link_viewer_lost_test.cpp
    link_simulator_lost_test.cpp
    killed_in_queue_test.cpp
  LIBS bondsim_ipc_link_test_support Threads::Threads
  LABELS ipc)
target_compile_definitions(ipc_link_tests PRIVATE
  LINK_VIEWER_PATH="$<TARGET_FILE:link_viewer>"
  LINK_SIMULATOR_PATH="$<TARGET_FILE:link_simulator>")
add_dependencies(ipc_link_tests link_viewer link_simulator)

# bondsim::coupling: a compiled model run against the fake viewer process
bondsim_add_gtest(coupling_tests
  SOURCES coupling_test.cpp
  LIBS bondsim::coupling bondsim_test_support
  LABELS ipc)
target_compile_definitions(coupling_tests PRIVATE LINK_VIEWER_PATH="$<TARGET_FILE:link_viewer>")
add_dependencies(coupling_tests link_viewer)

# coupling::RowReply: the delay of a held reply, and a realtime run against a real bondsim3d
bondsim_add_gui_gtest(reply_delay_test
  SOURCES reply_delay_test.cpp
  LIBS bondsim::coupling bondsim_test_support
  LABELS ipc)
target_compile_definitions(reply_delay_test PRIVATE BONDSIM3D="$<TARGET_FILE:bondsim3d>")
add_dependencies(reply_delay_test bondsim3d)
