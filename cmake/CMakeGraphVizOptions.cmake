# What `cmake --graphviz` draws for docs/architecture-graph.svg (scripts/architecture_graph):
# fragcheck's own libraries and executables and the links between them; no external
# libraries, tests, probes or benchmarks.
set(GRAPHVIZ_GRAPH_NAME "fragcheck")
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS "fragcheck_warnings" "fragcheck_tests" "fragcheck_bench" "lighting_unit_test"
    "layering_probe_.*" "walk_missing_kind_.*" "fragcheck_codegen_strict_compile" "fragcheck_codegen_test_headers"
    "consumer")
