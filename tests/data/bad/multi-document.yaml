# Bad: two YAML documents.
name: a
---
name: b
