<?xml version="1.0" encoding="UTF-8"?>
<!-- SSL game logs (SSL_LOG_FILE), plain or gzip, for skillscope-gui. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-skillscope-log">
    <comment>RoboCup SSL game log</comment>
    <magic priority="60">
      <match type="string" offset="0" value="SSL_LOG_FILE"/>
    </magic>
    <glob pattern="*.log"/>
    <glob pattern="*.log.gz"/>
    <sub-class-of type="application/octet-stream"/>
  </mime-type>
</mime-info>
