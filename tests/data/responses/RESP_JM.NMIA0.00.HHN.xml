<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:16.860292Z</Created>
  <Network code="JM">
    <Station code="NMIA0">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:16.858811Z</CreationDate>
      <Channel code="HNN" startDate="2013-10-08T00:00:00.000000Z" endDate="2599-12-31T23:59:59.000000Z" locationCode="00">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>100.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>160383.85597</Value>
            <Frequency>0.05</Frequency>
            <InputUnits>
              <Name>M/S**2</Name>
              <Description>Acceleration in Meters Per Second Per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S**2</Name>
                <Description>Acceleration in Meters Per Second Per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1784670000.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">30300.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">58900.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>0.25493</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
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
              <InputSampleRate unit="HERTZ">102400.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>629129.0</Value>
              <Frequency>0.05</Frequency>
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
              <InputSampleRate unit="HERTZ">102400.0</InputSampleRate>
              <Factor>8</Factor>
              <Offset>0</Offset>
              <Delay>0.00013672</Delay>
              <Correction>0.00013672</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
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
              <InputSampleRate unit="HERTZ">12800.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.00046875</Delay>
              <Correction>0.00046875</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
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
              <InputSampleRate unit="HERTZ">6400.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0009375</Delay>
              <Correction>0.0009375</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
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
              <InputSampleRate unit="HERTZ">3200.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.001875</Delay>
              <Correction>0.001875</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
          <Stage number="8">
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
              <InputSampleRate unit="HERTZ">1600.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.00375</Delay>
              <Correction>0.00375</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
          <Stage number="9">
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
              <InputSampleRate unit="HERTZ">800.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0075</Delay>
              <Correction>0.0075</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
          <Stage number="10">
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
              <Numerator>-7.15032e-07</Numerator>
              <Numerator>-5.60109e-06</Numerator>
              <Numerator>-2.62179e-06</Numerator>
              <Numerator>-4.31403e-05</Numerator>
              <Numerator>-4.64771e-06</Numerator>
              <Numerator>1.43006e-06</Numerator>
              <Numerator>2.34769e-05</Numerator>
              <Numerator>1.43006e-06</Numerator>
              <Numerator>-5.27932e-05</Numerator>
              <Numerator>-0.000366692</Numerator>
              <Numerator>0.000376107</Numerator>
              <Numerator>0.000854226</Numerator>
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
              <Numerator>0.390432</Numerator>
              <Numerator>0.589958</Numerator>
              <Numerator>0.390432</Numerator>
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
              <Numerator>0.000854226</Numerator>
              <Numerator>0.000376107</Numerator>
              <Numerator>-0.000366692</Numerator>
              <Numerator>-0.00041031</Numerator>
              <Numerator>2.52645e-05</Numerator>
              <Numerator>0.000261821</Numerator>
              <Numerator>0.000120602</Numerator>
              <Numerator>-9.99854e-05</Numerator>
              <Numerator>-0.000162312</Numerator>
              <Numerator>-9.79595e-05</Numerator>
              <Numerator>-2.94355e-05</Numerator>
              <Numerator>-3.09847e-06</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">400.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.125</Delay>
              <Correction>0.125</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
          <Stage number="11">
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
              <Numerator>-4.7042e-05</Numerator>
              <Numerator>-0.000186167</Numerator>
              <Numerator>-0.000292263</Numerator>
              <Numerator>-0.000145131</Numerator>
              <Numerator>0.000212191</Numerator>
              <Numerator>0.000310279</Numerator>
              <Numerator>-0.000124111</Numerator>
              <Numerator>-0.000523471</Numerator>
              <Numerator>-0.000114103</Numerator>
              <Numerator>0.000692624</Numerator>
              <Numerator>0.000534481</Numerator>
              <Numerator>-0.000695627</Numerator>
              <Numerator>-0.00109999</Numerator>
              <Numerator>0.000406366</Numerator>
              <Numerator>0.00169853</Numerator>
              <Numerator>0.000273246</Numerator>
              <Numerator>-0.00213993</Numerator>
              <Numerator>-0.00136523</Numerator>
              <Numerator>0.00218096</Numerator>
              <Numerator>0.0027785</Numerator>
              <Numerator>-0.00156841</Numerator>
              <Numerator>-0.00427885</Numerator>
              <Numerator>0.000108097</Numerator>
              <Numerator>0.00549495</Numerator>
              <Numerator>0.00226304</Numerator>
              <Numerator>-0.00595036</Numerator>
              <Numerator>-0.00541087</Numerator>
              <Numerator>0.00513563</Numerator>
              <Numerator>0.00895507</Numerator>
              <Numerator>-0.00260134</Numerator>
              <Numerator>-0.0122651</Numerator>
              <Numerator>-0.00193975</Numerator>
              <Numerator>0.014478</Numerator>
              <Numerator>0.00851968</Numerator>
              <Numerator>-0.0145601</Numerator>
              <Numerator>-0.0168652</Numerator>
              <Numerator>0.0113402</Numerator>
              <Numerator>0.0263838</Numerator>
              <Numerator>-0.0034461</Numerator>
              <Numerator>-0.0362236</Numerator>
              <Numerator>-0.011103</Numerator>
              <Numerator>0.0453779</Numerator>
              <Numerator>0.03664</Numerator>
              <Numerator>-0.0528236</Numerator>
              <Numerator>-0.0888721</Numerator>
              <Numerator>0.057688</Numerator>
              <Numerator>0.312634</Numerator>
              <Numerator>0.441072</Numerator>
              <Numerator>0.312634</Numerator>
              <Numerator>0.057688</Numerator>
              <Numerator>-0.0888721</Numerator>
              <Numerator>-0.0528236</Numerator>
              <Numerator>0.03664</Numerator>
              <Numerator>0.0453779</Numerator>
              <Numerator>-0.011103</Numerator>
              <Numerator>-0.0362236</Numerator>
              <Numerator>-0.0034461</Numerator>
              <Numerator>0.0263838</Numerator>
              <Numerator>0.0113402</Numerator>
              <Numerator>-0.0168652</Numerator>
              <Numerator>-0.0145601</Numerator>
              <Numerator>0.00851968</Numerator>
              <Numerator>0.014478</Numerator>
              <Numerator>-0.00193975</Numerator>
              <Numerator>-0.0122651</Numerator>
              <Numerator>-0.00260134</Numerator>
              <Numerator>0.00895507</Numerator>
              <Numerator>0.00513563</Numerator>
              <Numerator>-0.00541087</Numerator>
              <Numerator>-0.00595036</Numerator>
              <Numerator>0.00226304</Numerator>
              <Numerator>0.00549495</Numerator>
              <Numerator>0.000108097</Numerator>
              <Numerator>-0.00427885</Numerator>
              <Numerator>-0.00156841</Numerator>
              <Numerator>0.0027785</Numerator>
              <Numerator>0.00218096</Numerator>
              <Numerator>-0.00136523</Numerator>
              <Numerator>-0.00213993</Numerator>
              <Numerator>0.000273246</Numerator>
              <Numerator>0.00169853</Numerator>
              <Numerator>0.000406366</Numerator>
              <Numerator>-0.00109999</Numerator>
              <Numerator>-0.000695627</Numerator>
              <Numerator>0.000534481</Numerator>
              <Numerator>0.000692624</Numerator>
              <Numerator>-0.000114103</Numerator>
              <Numerator>-0.000523471</Numerator>
              <Numerator>-0.000124111</Numerator>
              <Numerator>0.000310279</Numerator>
              <Numerator>0.000212191</Numerator>
              <Numerator>-0.000145131</Numerator>
              <Numerator>-0.000292263</Numerator>
              <Numerator>-0.000186167</Numerator>
              <Numerator>-4.7042e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.235</Delay>
              <Correction>0.235</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.05</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
