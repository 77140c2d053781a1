fasc_antlr_grammar(fasc_grammar_fas GRAMMAR ${CMAKE_CURRENT_SOURCE_DIR}/Fas.g4 NAMESPACE fas::grammar)
fasc_antlr_grammar(fasc_grammar_aog GRAMMAR ${CMAKE_CURRENT_SOURCE_DIR}/Aog.g4 NAMESPACE fas::grammar)
