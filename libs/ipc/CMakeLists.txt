# bondsim::ipc: the simulator <-> viewer channel (lock-free queues in POSIX shared memory), its wire protocol,
# and the session layer on top (ViewerLink, SimulatorLink, FramePacer)
bondsim_add_library(ipc
  SOURCES
    src/binding.cpp
    src/channel.cpp
    src/channel_error.cpp
    src/channel_name.cpp
    src/channel_owner.cpp
    src/decode.cpp
    src/encode.cpp
    src/frame_pacer.cpp
    src/futex.cpp
    src/link_error.cpp
    src/link_text.cpp
    src/message.cpp
    src/pacing_options.cpp
    src/pacing_stats.cpp
    src/peer.cpp
    src/queue_access.cpp
    src/ring_queue.cpp
    src/shape_check.cpp
    src/simulator_connect.cpp
    src/simulator_link.cpp
    src/simulator_session.cpp
    src/test_hook.cpp
    src/viewer_link.cpp
    src/viewer_session.cpp
    src/viewer_status.cpp
    src/wire_reader.cpp
    src/wire_writer.cpp
  PRIVATE_DEPS Threads::Threads rt)

# the run-side coupling of a compiled model to a viewer (needs bondsim::dae, so a target of its own)
add_subdirectory(coupling)
