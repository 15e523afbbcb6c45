strata_add_gtest(model_tests
  SOURCES KdTreeTest.cpp InterpolatorTest.cpp StratColumnTest.cpp LayerCakeTest.cpp
          LayerCakeStiffTest.cpp CrossValidationTest.cpp RealBoreholeTest.cpp GridAdviceTest.cpp
  LIBS strata::model)
target_compile_definitions(model_tests PRIVATE
  STRATA_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/real")
