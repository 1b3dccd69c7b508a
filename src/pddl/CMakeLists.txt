add_library(di_pddl STATIC model.cpp lexer.cpp parser.cpp writer.cpp validator.cpp)
target_link_libraries(di_pddl PUBLIC di_core)
