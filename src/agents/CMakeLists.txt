# The processes (MRROC++'s MP, ECP, EDP, VSP) in deterministic lock-step on sim time.
bimanip_layer(agents
  SOURCES
    cube_task.cpp
    ecp.cpp
    edp.cpp
    event_log.cpp
    lock_step.cpp
    mp.cpp
    pick_up_task.cpp
    plan_execution.cpp
    skill_times.cpp
    stage_record.cpp
    view_point.cpp
    vsp.cpp
  PUBLIC_DEPS bimanip::effector bimanip::skill_library bimanip::task nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt
)
