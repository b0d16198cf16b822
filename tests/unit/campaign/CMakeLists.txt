cfddem_test(unit_campaign SOURCES campaign_plan_test.cpp slurm_script_test.cpp slurm_queue_test.cpp adaptive_run_test.cpp sweep_refinement_test.cpp
            shipped_campaigns_test.cpp run_reuse_test.cpp DEPS cfddem_campaign)
target_compile_definitions(unit_campaign PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
