# Bad: the top level is a sequence.
- name: base
- world: {}
