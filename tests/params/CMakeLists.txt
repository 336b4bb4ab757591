# Parameter files: the generated docs/parameters.md must match the schemas and sets.
add_test(NAME params.docs_current
         COMMAND ${VSV_VENV_PYTHON} ${VSV_SOURCE_DIR}/tools/gen_param_docs.py --check)
set_tests_properties(params.docs_current PROPERTIES LABELS plant)
