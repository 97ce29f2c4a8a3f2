# Mutation tests of the default gates: deliberately wrong integrators and
# forces that the gates must catch, and the same gates passing on the real code.
odeval_test(gates_mutants_test
  SOURCES mutants_test.cpp
  LIBS odeval::studies
  LABELS gates)
