control:
  law: skyhoook
