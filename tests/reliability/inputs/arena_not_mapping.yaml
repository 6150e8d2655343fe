s3cr3t line one
s3cr3t line two
