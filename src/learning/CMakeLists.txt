# Scene graphs, datasets, the relevance estimators and model files; the networks themselves
# (GATConv, training, libtorch archives) are a module loaded on first use (learning/backend.h), so
# that programs that never touch a network do not pay libtorch's start-up.
add_library(di_learning STATIC scene_graph.cpp graph_batch.cpp dataset.cpp dataset_io.cpp
                               model_metadata.cpp relevance_model.cpp backend.cpp
                               policy_rollout.cpp policy_features.cpp bc_policy.cpp
                               prior_training.cpp)
target_link_libraries(di_learning PUBLIC di_inference di_tasks di_demo di_tamp di_core
                                  PRIVATE TBB::tbb ${CMAKE_DL_LIBS})
target_compile_definitions(di_learning PRIVATE
                           DI_LEARNING_BACKEND="$<TARGET_FILE:di_learning_torch>"
                           DI_INSTALLED_LEARNING_BACKEND="${DI_INSTALL_FULL_LIBDIR}/$<TARGET_FILE_NAME:di_learning_torch>")

# The libtorch code, as objects for the module and for the tests and benchmarks that reach into it.
add_library(di_learning_nn OBJECT nn.cpp graph_batch.cpp)
# graph_batch.cpp is in both targets: its own unit, so that a program linking both (the learning
# benchmarks) takes it from the objects and never pulls a second copy out of the archive.
set_source_files_properties(graph_batch.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(di_learning_nn PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(di_learning_nn PUBLIC ${DI_SOURCE_DIR}/src)
target_link_libraries(di_learning_nn PUBLIC torch fmt::fmt spdlog::spdlog)
# GCC 12 under the sanitizers reports a false maybe-uninitialized inside libtorch's headers
# (c10::optional<at::Generator> copied by Tensor::uniform_), at the line of ours that inlines it;
# -isystem cannot silence a warning reported there, so it is off for the code that includes them.
target_compile_options(di_learning_nn PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_library(di_learning_torch MODULE torch_backend.cpp)
target_link_libraries(di_learning_torch PRIVATE di_learning_nn)
# Every program that links the layer can load its module.
add_dependencies(di_learning di_learning_torch)
