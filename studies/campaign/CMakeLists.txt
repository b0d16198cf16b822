find_package(Threads REQUIRED)
cfddem_module(cfddem_campaign
  SOURCES campaign_spec.cpp run_plan.cpp grid_target.cpp sweep_refinement.cpp result_store.cpp local_executor.cpp campaign_lock.cpp
          campaign_runner.cpp batch_runner.cpp slurm_script.cpp external_command.cpp slurm_queue.cpp
          slurm_task_state.cpp slurm_executor.cpp solver_precheck.cpp adaptive_run.cpp run_reuse.cpp run_progress.cpp
  DEPS cfddem_core cfddem_analysis cfddem_refmap nlohmann_json::nlohmann_json Threads::Threads)
