// Test-only shim for the SUNDIALS 7.x compatibility build (scripts/run_tests.sh, stage
// "sundials7"). That stage compiles and runs walker's C++ tests against the SUNDIALS 7.9
// static libraries shipped inside the PyPI wheel `sundials4py` (the only SUNDIALS 7 this
// project can obtain from a package registry). Those libraries were built for the Python
// bindings and call back into the binding layer to destroy its per-object Python function
// tables; outside Python these tables are never created (always null), so the destroy
// hooks have nothing to do. Never linked into the library or the Python package.
extern "C" {
void cvode_user_supplied_fn_table_destroy(void*) {}
void SUNContextFunctionTable_Destroy(void*) {}
void SUNLinearSolverFunctionTable_Destroy(void*) {}
void SUNLoggerFunctionTable_Destroy(void*) {}
void SUNNonlinearSolverFunctionTable_Destroy(void*) {}
void SUNMatrixFunctionTable_Destroy(void*) {}
void N_VectorFunctionTable_Destroy(void*) {}
void SUNAdaptControllerFunctionTable_Destroy(void*) {}
void SUNStepperFunctionTable_Destroy(void*) {}
}
