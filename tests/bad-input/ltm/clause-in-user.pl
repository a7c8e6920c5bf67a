% A clause for another module: user's term_expansion/2 would rewrite every file read afterwards.
user:term_expansion(X, X).
