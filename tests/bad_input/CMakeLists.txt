# The bad-input corpus (README.md here), bad_input.<case> (tests/case_corpus.cmake).
ergopop_add_case_corpus(bad_input)
