hamilton_add_tests(solve LIBS hamilton_solve hamilton_synthetic)
# The model gap fill is filled through reconstruct's FillGaps, as app/ does.
target_link_libraries(solve_model_fill_test PRIVATE hamilton_reconstruct)
