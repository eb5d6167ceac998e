# expect: expected a mapping at the top level
- case: T
