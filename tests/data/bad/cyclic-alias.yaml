# Bad: an alias inside the node it names.
name: base
obstacles: &loop [*loop]
