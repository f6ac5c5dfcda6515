# Golden regression tests (README.md here), regression.<case> (tests/case_corpus.cmake).
ergopop_add_case_corpus(regression)
