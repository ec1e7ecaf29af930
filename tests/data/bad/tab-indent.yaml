# Bad: not YAML (a tab in the indentation).
name: base
world:
	bounds: [0, 0, 550, 400]
