find_package(Torch REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
dfslam_module(net
  SOURCES net_config.cpp code_fit.cpp training_data.cpp feature_net.cpp depth_decoder.cpp convex_upsample.cpp code_encoders.cpp depth_code_model.cpp losses.cpp trainer.cpp depth_net.cpp net_eval.cpp
  PUBLIC_DEPS df::core df::io df::eval
  PRIVATE_DEPS ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# libtorch's CMake config adds -D_GLIBCXX_USE_CXX11_ABI etc. through the torch target; keep them private.
# The shipped weights are found in the source tree's models/ folder.
target_compile_definitions(df_net PRIVATE DFSLAM_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
# Under ThreadSanitizer (make test-tsan) the network's kernels took minutes per prediction, so they
# are left uninstrumented: the network is only ever called from one thread (the tracking thread
# makes the keyframes), so there is nothing of dfslam's threading in it to check.
if(DFSLAM_TSAN)
  target_compile_options(df_net PRIVATE -fno-sanitize=thread)
endif()
