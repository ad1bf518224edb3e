# expect: expected a mapping of scenario keys at the top level
- 1
- 2
