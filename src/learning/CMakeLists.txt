# Scene graphs, GATConv, the relevance estimators, datasets, training and model files (libtorch).
# libtorch stays private: no public header of this layer includes it (learning/nn.h is internal),
# so the layers and programs that use this one compile without its headers.
add_library(di_learning STATIC scene_graph.cpp dataset.cpp nn.cpp relevance_model.cpp)
target_link_libraries(di_learning PUBLIC di_inference di_tasks di_demo di_tamp di_core
                                  PRIVATE torch TBB::tbb)
