#Evaluation protocols over the whole stack(DESIGN.md : uses every layer above it).
add_library(di_experiments STATIC inference_benchmark.cpp track_benchmark.cpp)
    target_link_libraries(di_experiments PUBLIC di_inference di_tasks)
