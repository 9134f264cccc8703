// Placeholder so that the module target exists before its first source lands; remove when adding one.
