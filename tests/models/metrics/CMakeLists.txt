telos_test(telos_models_metrics_tests SOURCES estimator_metrics_test.cpp DEPS telos::models)
