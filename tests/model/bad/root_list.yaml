# the file is a list, not a map of sections
- domain
- types
