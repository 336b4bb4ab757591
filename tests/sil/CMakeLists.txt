# SIL harness tests (label sil): metrics, determinism, comparison, divergence, CLI, bus log.
vsv_add_gtest(sil_metrics_test LABEL sil SOURCES metrics_test.cpp LIBS vsv_sil)
vsv_add_gtest(sil_run_test LABEL sil SOURCES run_test.cpp LIBS vsv_sil)
