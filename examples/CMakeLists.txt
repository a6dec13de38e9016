# examples added below
