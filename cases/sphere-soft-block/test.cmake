# Runs of this case (tests/CMakeLists.txt includes every cases/*/test.cmake): FACT 0.001 (ci)
# and FACT 0.1 (fact01), about 26 s each of CPU.
plunge_case_test(sphere_soft_block validation sphere-soft-block)
# FACT 0.1: the spiking of the default factor (README: with a rigid ball, every-step rows).
plunge_case_test(sphere_soft_block_fact01 validation sphere-soft-block --case case-fact01.yaml
                 --variant fact01)
