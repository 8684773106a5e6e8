<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:16.928230Z</Created>
  <Network code="XF">
    <Station code="H1100">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:16.927149Z</CreationDate>
      <Channel code="LHZ" startDate="2004-06-21T05:46:26.000000Z" endDate="2005-12-31T23:59:59.000000Z" locationCode="02">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>1000.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>786432000.0</Value>
            <Frequency>5.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>573000000.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">5.0</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-0.03701</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.03701</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-0.03701</Real>
                <Imaginary minusError="0.0" plusError="0.0">-0.03701</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-1131.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-1005.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-502.7</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>5.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.0</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">128000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>524288.0</Value>
              <Frequency>5.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000244141</Numerator>
              <Numerator>0.000976562</Numerator>
              <Numerator>0.00244141</Numerator>
              <Numerator>0.00488281</Numerator>
              <Numerator>0.00854492</Numerator>
              <Numerator>0.0136719</Numerator>
              <Numerator>0.0205078</Numerator>
              <Numerator>0.0292969</Numerator>
              <Numerator>0.0393066</Numerator>
              <Numerator>0.0498047</Numerator>
              <Numerator>0.0600586</Numerator>
              <Numerator>0.0693359</Numerator>
              <Numerator>0.0769043</Numerator>
              <Numerator>0.0820312</Numerator>
              <Numerator>0.0839844</Numerator>
              <Numerator>0.0820312</Numerator>
              <Numerator>0.0769043</Numerator>
              <Numerator>0.0693359</Numerator>
              <Numerator>0.0600586</Numerator>
              <Numerator>0.0498047</Numerator>
              <Numerator>0.0393066</Numerator>
              <Numerator>0.0292969</Numerator>
              <Numerator>0.0205078</Numerator>
              <Numerator>0.0136719</Numerator>
              <Numerator>0.00854492</Numerator>
              <Numerator>0.00488281</Numerator>
              <Numerator>0.00244141</Numerator>
              <Numerator>0.000976562</Numerator>
              <Numerator>0.000244141</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">128000.0</InputSampleRate>
              <Factor>8</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000244141</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.225586</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.000244141</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">16000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="5">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000244141</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.225586</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.000244141</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">8000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="6">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>0.000244141</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.225586</Numerator>
              <Numerator>0.193359</Numerator>
              <Numerator>0.12085</Numerator>
              <Numerator>0.0537109</Numerator>
              <Numerator>0.0161133</Numerator>
              <Numerator>0.00292969</Numerator>
              <Numerator>0.000244141</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">4000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="7">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-7.15033e-07</Numerator>
              <Numerator>-5.60109e-06</Numerator>
              <Numerator>-2.62179e-06</Numerator>
              <Numerator>-4.31403e-05</Numerator>
              <Numerator>-4.64771e-06</Numerator>
              <Numerator>1.43007e-06</Numerator>
              <Numerator>2.34769e-05</Numerator>
              <Numerator>1.43007e-06</Numerator>
              <Numerator>-5.27932e-05</Numerator>
              <Numerator>-0.000366692</Numerator>
              <Numerator>0.000376107</Numerator>
              <Numerator>0.000854225</Numerator>
              <Numerator>3.05081e-05</Numerator>
              <Numerator>-0.00127621</Numerator>
              <Numerator>-0.000910951</Numerator>
              <Numerator>0.00127669</Numerator>
              <Numerator>0.00215165</Numerator>
              <Numerator>-0.000461554</Numerator>
              <Numerator>-0.00333765</Numerator>
              <Numerator>-0.00140933</Numerator>
              <Numerator>0.00377072</Numerator>
              <Numerator>0.00419414</Numerator>
              <Numerator>-0.00264288</Numerator>
              <Numerator>-0.00720121</Numerator>
              <Numerator>-0.000644006</Numerator>
              <Numerator>0.009184</Numerator>
              <Numerator>0.00608445</Numerator>
              <Numerator>-0.00857824</Numerator>
              <Numerator>-0.0127401</Numerator>
              <Numerator>0.00398225</Numerator>
              <Numerator>0.0186261</Numerator>
              <Numerator>0.0052052</Numerator>
              <Numerator>-0.0209407</Numerator>
              <Numerator>-0.0181629</Numerator>
              <Numerator>0.0166669</Numerator>
              <Numerator>0.0322447</Numerator>
              <Numerator>-0.00346588</Numerator>
              <Numerator>-0.0429528</Numerator>
              <Numerator>-0.0193265</Numerator>
              <Numerator>0.044309</Numerator>
              <Numerator>0.0497909</Numerator>
              <Numerator>-0.0294164</Numerator>
              <Numerator>-0.0826078</Numerator>
              <Numerator>-0.00934166</Numerator>
              <Numerator>0.107552</Numerator>
              <Numerator>0.0816604</Numerator>
              <Numerator>-0.10311</Numerator>
              <Numerator>-0.204208</Numerator>
              <Numerator>-3.12231e-05</Numerator>
              <Numerator>0.390433</Numerator>
              <Numerator>0.589958</Numerator>
              <Numerator>0.390433</Numerator>
              <Numerator>-3.12231e-05</Numerator>
              <Numerator>-0.204208</Numerator>
              <Numerator>-0.10311</Numerator>
              <Numerator>0.0816604</Numerator>
              <Numerator>0.107552</Numerator>
              <Numerator>-0.00934166</Numerator>
              <Numerator>-0.0826078</Numerator>
              <Numerator>-0.0294164</Numerator>
              <Numerator>0.0497909</Numerator>
              <Numerator>0.044309</Numerator>
              <Numerator>-0.0193265</Numerator>
              <Numerator>-0.0429528</Numerator>
              <Numerator>-0.00346588</Numerator>
              <Numerator>0.0322447</Numerator>
              <Numerator>0.0166669</Numerator>
              <Numerator>-0.0181629</Numerator>
              <Numerator>-0.0209407</Numerator>
              <Numerator>0.0052052</Numerator>
              <Numerator>0.0186261</Numerator>
              <Numerator>0.00398225</Numerator>
              <Numerator>-0.0127401</Numerator>
              <Numerator>-0.00857824</Numerator>
              <Numerator>0.00608445</Numerator>
              <Numerator>0.009184</Numerator>
              <Numerator>-0.000644006</Numerator>
              <Numerator>-0.00720121</Numerator>
              <Numerator>-0.00264288</Numerator>
              <Numerator>0.00419414</Numerator>
              <Numerator>0.00377072</Numerator>
              <Numerator>-0.00140933</Numerator>
              <Numerator>-0.00333765</Numerator>
              <Numerator>-0.000461554</Numerator>
              <Numerator>0.00215165</Numerator>
              <Numerator>0.00127669</Numerator>
              <Numerator>-0.000910951</Numerator>
              <Numerator>-0.00127621</Numerator>
              <Numerator>3.05081e-05</Numerator>
              <Numerator>0.000854225</Numerator>
              <Numerator>0.000376107</Numerator>
              <Numerator>-0.000366692</Numerator>
              <Numerator>-0.000410309</Numerator>
              <Numerator>2.52645e-05</Numerator>
              <Numerator>0.000261821</Numerator>
              <Numerator>0.000120602</Numerator>
              <Numerator>-9.99854e-05</Numerator>
              <Numerator>-0.000162312</Numerator>
              <Numerator>-9.79594e-05</Numerator>
              <Numerator>-2.94355e-05</Numerator>
              <Numerator>-3.09847e-06</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
