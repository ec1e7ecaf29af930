# Bad: the top level is a scalar.
hello
