" fasc's files: rule sets (.fas) and AND/OR graphs (.aog).
autocmd BufNewFile,BufRead *.fas setfiletype fas
autocmd BufNewFile,BufRead *.aog setfiletype aog
