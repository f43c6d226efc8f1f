# a comment
# and another
,
